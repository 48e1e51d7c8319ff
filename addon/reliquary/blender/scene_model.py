"""Puts a workflow.ModelResult in the scene (the headless run): component meshes with their inserts,
the merged model, the web model and the walkthrough camera, as the operators would have made them.
Only moves data into Blender; the work was done by reliquary.workflow."""
from .finish import MODEL_INSERTS, add_camera, apply_merge, apply_simplify, export_glb, model_object
from .meshes import apply_reconstruct
from .objects import apply_inserts, objects_of


def apply_model(context, result):
    """Main thread: every piece of `result` as objects (replacing earlier ones)."""
    apply_reconstruct(context, [(c.name, c.mesh, c.points, c.holes.inserts) for c in result.components])
    if result.model is None:
        return None
    apply_inserts(context, MODEL_INSERTS, result.inserts)  # the seams step's strips and closings, one piece each
    pieces = objects_of(context.scene, ("mesh",)) + objects_of(context.scene, ("insert",))
    model = apply_merge(context, result.model, pieces)
    if result.web is not None:
        apply_simplify(context, model, result.web)
    if result.view is not None:
        add_camera(context, result.view)
    return model


def export_model(context, path):
    """The web model (else the model) through Blender's glTF exporter; returns the path."""
    obj = model_object(context.scene)
    if obj is None:
        raise ValueError("export: the scene has no model")
    return export_glb(context, obj, path)
