// Decodes one of our meshopt-compressed .glb files with three.js's MeshoptDecoder (what the viewer
// uses) and prints JSON: positions in metres (the node's dequantising transform applied), indices,
// colours, texture coordinates.   node tests/web/decode_glb.mjs FILE.glb
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const decoderPath = path.resolve(here, '../../addon/reliquary/web/node_modules/three/examples/jsm/libs/meshopt_decoder.module.js');
const { MeshoptDecoder } = await import(pathToFileURL(decoderPath).href);
await MeshoptDecoder.ready;

const buf = fs.readFileSync(process.argv[2]);
const jsonLen = buf.readUInt32LE(12);
const doc = JSON.parse(buf.subarray(20, 20 + jsonLen).toString('utf8'));
const binStart = 20 + jsonLen + 8;
const bin = buf.subarray(binStart, binStart + buf.readUInt32LE(20 + jsonLen));

function view(i) {
  const bv = doc.bufferViews[i];
  const ext = bv.extensions && bv.extensions.EXT_meshopt_compression;
  if (!ext) return new Uint8Array(bin.buffer, bin.byteOffset + (bv.byteOffset || 0), bv.byteLength);
  const out = new Uint8Array(ext.count * ext.byteStride);
  const src = new Uint8Array(bin.buffer, bin.byteOffset + (ext.byteOffset || 0), ext.byteLength);
  MeshoptDecoder.decodeGltfBuffer(out, ext.count, ext.byteStride, src, ext.mode, ext.filter || 'NONE');
  return out;
}
function accessor(i) {
  const a = doc.accessors[i];
  const bv = doc.bufferViews[a.bufferView];
  const raw = view(a.bufferView);
  const T = { 5121: Uint8Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array }[a.componentType];
  const width = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[a.type];
  const stride = (bv.byteStride || (bv.extensions && bv.extensions.EXT_meshopt_compression.byteStride) || T.BYTES_PER_ELEMENT * width) / T.BYTES_PER_ELEMENT;
  const all = new T(raw.buffer, raw.byteOffset, raw.byteLength / T.BYTES_PER_ELEMENT);
  const out = [];
  for (let k = 0; k < a.count; k++) for (let c = 0; c < width; c++) out.push(all[k * stride + c]);
  return { data: out, width };
}
const node = doc.nodes[0];
const prim = doc.meshes[node.mesh].primitives[0];
const q = accessor(prim.attributes.POSITION);
const s = node.scale || [1, 1, 1], t = node.translation || [0, 0, 0];
const positions = q.data.map((v, k) => v * s[k % 3] + t[k % 3]);
const result = { positions, indices: accessor(prim.indices).data, extensionsRequired: doc.extensionsRequired };
if (prim.attributes.COLOR_0 !== undefined) result.colors = accessor(prim.attributes.COLOR_0).data;
if (prim.attributes.TEXCOORD_0 !== undefined) result.uv = accessor(prim.attributes.TEXCOORD_0).data.map((v) => v / 65535);
process.stdout.write(JSON.stringify(result));
