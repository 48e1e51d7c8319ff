// The text-row number parsers: the plain-decimal fast path must give exactly what fast_float and
// strtod give, or decline; the readers built on it must parse and report errors as before.
#include <gtest/gtest.h>

#include <fast_float/fast_float.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../native/src/detail/text_rows.h"
#include "reliquary/scan_io.h"
#include "test_helpers.h"

namespace {

using rq::detail::parse_number;
using rq::detail::parse_plain_decimal;

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, 8);
  return b;
}

// What fast_float (with an optional leading '+') makes of `s`, followed by a separator.
struct Reference {
  bool ok = false;
  double value = 0;
  size_t length = 0;
};

Reference reference(const std::string& s) {
  const std::string padded = s + " ";
  const char* b = padded.data();
  const char* e = b + padded.size();
  Reference r;
  const char* p = b;
  if (*p == '+') ++p;
  auto res = fast_float::from_chars(p, e, r.value);
  r.ok = res.ec == std::errc() && *res.ptr == ' ';
  r.length = size_t(res.ptr - b);
  return r;
}

// Runs the fast path on `s` + terminator + padding; checks any value it gives against fast_float
// and strtod. Returns whether the fast path took the number.
bool check_plain(const std::string& s, char terminator = ' ') {
  std::string buffer = s;
  buffer += terminator;
  buffer += std::string(32, 'x');  // readable bytes after the number, as the caller guarantees
  const char* p = buffer.data();
  double v = -12345.0;
  const bool took = parse_plain_decimal(p, v);
  if (!took) {
    EXPECT_EQ(p, buffer.data()) << s;  // untouched when declined
    EXPECT_EQ(v, -12345.0) << s;
    return false;
  }
  const Reference ref = reference(s);
  EXPECT_TRUE(ref.ok) << "fast path took '" << s << "', fast_float rejects it";
  EXPECT_EQ(size_t(p - buffer.data()), s.size()) << s;
  EXPECT_EQ(bits(v), bits(ref.value)) << s << ": fast path " << v << ", fast_float " << ref.value;
  std::string no_plus = s[0] == '+' ? s.substr(1) : s;
  EXPECT_EQ(bits(v), bits(std::strtod(no_plus.c_str(), nullptr))) << s;
  return true;
}

TEST(PlainDecimal, EdgeCasesAgreeWithFastFloat) {
  const char* taken[] = {"0", "-0", "+0", "5", "-5", "+5", "5.", "-5.", ".5", "-.5", "+.5", "0.0",
                         "-0.000", "007", "00000000", "00000000.00000000", "12345678",
                         "12345678.12345678", "-90071992.54740992", "0.1", "0.3", "-2048", "255",
                         "512312.345", "5401213.789", "1.00000001", "0.00000001", "90071992.54740992",
                         "3.14159265", "99999999", "0.99999999"};
  for (const char* s : taken) EXPECT_TRUE(check_plain(s)) << s;
  // Declined: fast_float (or an error) decides.
  const char* declined[] = {"", "-", "+", ".", "-.", "1e5", "1.5E-3", "2.5e+10", "nan", "-nan",
                            "inf", "-inf", "infinity", "0x10", "1.2.3", "123456789", "123456789.5",
                            "1.123456789", "000000001", "90071992.54740993", "-99999999.99999999", "99999999.999999999",
                            "--5", "+-5", "-+5", "1-2", "5a", "abc", "1..2", "1/2", "7:"};
  for (const char* s : declined) EXPECT_FALSE(check_plain(s)) << s;
}

TEST(PlainDecimal, TerminatorsAreSeparatorsOrNewline) {
  for (char t : {' ', '\t', ',', ';', '\r', '\n'}) EXPECT_TRUE(check_plain("-12.5", t)) << int(t);
  for (char t : {'x', 'e', 'E', '.', '-', '+', '0', '\0', '/', ':'}) EXPECT_FALSE(check_plain("-12.5", t)) << t;
}

TEST(PlainDecimal, RandomNumbersAgreeWithFastFloatAndStrtod) {
  std::mt19937_64 rng(7);
  const char* signs[] = {"", "-", "+"};
  int taken = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string s = signs[rng() % 3];
    const int whole = int(rng() % 11), frac = int(rng() % 11);
    for (int k = 0; k < whole; ++k) s += char('0' + rng() % 10);
    if (rng() % 4 != 0) {
      s += '.';
      for (int k = 0; k < frac; ++k) s += char('0' + rng() % 10);
    }
    if (rng() % 16 == 0) s += (rng() % 2 ? "e" : "E") + std::to_string(int(rng() % 40) - 20);
    taken += check_plain(s);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(taken, 50000);  // the fast path really was exercised
}

TEST(PlainDecimal, SurveyCoordinatesMatchStrtod) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-6e6, 6e6);
  char text[64];
  for (int i = 0; i < 100000; ++i) {
    std::snprintf(text, sizeof text, "%.*f", int(rng() % 9), u(rng));
    ASSERT_TRUE(check_plain(text)) << text;
  }
}

TEST(ParseNumber, AnyFastFloatNumberEndingAtASeparator) {
  const std::string s = "1.5e3 +7 -inf 12x";
  const char* e = s.data() + s.size();
  double v = 0;
  const char* p = parse_number(s.data(), e, v);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(v, 1500.0);
  p = parse_number(p + 1, e, v);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(v, 7.0);
  p = parse_number(p + 1, e, v);
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(std::isinf(v) && v < 0);
  EXPECT_EQ(parse_number(p + 1, e, v), nullptr);  // "12x"
}

rq::ReadResult read_text(const std::string& text, const std::string& name) {
  rq::ReadOptions o;
  o.offset = Eigen::Vector3d::Zero();
  return rq::read_point_cloud_from_memory(text.data(), text.size(), name, o);
}

// Any exception: the reader's parse errors are std::runtime_error, its argument errors std::invalid_argument.
std::string error_of(const std::string& text, const std::string& name) {
  return rq::test::error_of<std::exception>([&] { read_text(text, name); });
}

// Rows mixing plain decimals with exponents, long mantissas, signs and odd separators: every value
// must be what strtod gives (as float), wherever the row falls (fast path or general path).
TEST(TextRows, MixedShapesReadAsStrtodValues) {
  std::mt19937_64 rng(11);
  std::string text;
  std::vector<double> expected;
  const char* forms[] = {"%.3f", "%.6f", "%.0f", "%.8f", "%.12f", "%e", "%.3E", "%+.2f", "%g"};
  const char* seps[] = {" ", "\t", ",", " ; ", "  "};
  const int rows = 30000;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 3; ++c) {
      char num[64];
      std::snprintf(num, sizeof num, forms[rng() % 9], (double(rng() % 2000001) - 1e6) / 997.0);
      text += num;
      expected.push_back(std::strtod(num[0] == '+' ? num + 1 : num, nullptr));
      text += c < 2 ? seps[rng() % 5] : (rng() % 3 ? "\n" : " \r\n");
    }
  }
  auto res = read_text(text, "mixed.xyz");
  ASSERT_EQ(res.cloud.size(), rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(res.cloud.positions(r, c), float(expected[3 * r + c])) << "row " << r << " col " << c;
}

TEST(TextRows, LastLineWithoutNewlineAndShortFiles) {
  EXPECT_EQ(read_text("1 2 3", "a.xyz").cloud.size(), 1);
  EXPECT_EQ(read_text("1 2 3\n4 5 6", "a.xyz").cloud.positions(1, 2), 6.f);
  std::string many;
  for (int i = 0; i < 100; ++i) many += std::to_string(i) + ".25 1 2\n";
  many += "7.5 8.5 9.5";  // ends inside the last 64 bytes: general path
  auto r = read_text(many, "a.xyz");
  ASSERT_EQ(r.cloud.size(), 101);
  EXPECT_EQ(r.cloud.positions(99, 0), 99.25f);
  EXPECT_EQ(r.cloud.positions(100, 2), 9.5f);
}

// Errors name the file, the line (counted across the parallel chunks) and the problem.
TEST(TextRows, ErrorsNameFileLineAndProblemAcrossChunks) {
  const std::string line = "512312.345 5401213.789 112.345 -1234 12 200 45\n";
  std::string body;
  for (int i = 0; i < 200000; ++i) body += line;  // 9.4 MB: three chunks
  std::string bad = body;
  const size_t at = 150000 * line.size();
  bad.replace(at, 10, "512312.3x5");
  EXPECT_EQ(error_of(bad, "big.pts"), "big.pts: line 150001: column 1: '512312.3x5' is not a number");
  bad = body;
  bad.replace(at + 11, 11, "5401213e-03");  // an exponent: this line takes the general path
  EXPECT_EQ(read_text(bad, "big.pts").cloud.size(), 200000);
  bad = body;
  bad.replace(at + 31, 5, "-1234 9");  // one column too many
  EXPECT_EQ(error_of(bad, "big.pts"), "big.pts: line 150001: expected 7 columns, got 8");
  bad = body;
  bad.replace(at + 37, 2, "1a");
  EXPECT_EQ(error_of(bad, "big.pts"), "big.pts: line 150001: column 5: '1a' is not a number");
  EXPECT_EQ(error_of("1 2 3 0 1 2 300\n", "c.pts"),
            "c.pts: line 1: colour value 300.000000 outside 0..255 (column 7)");
}

}  // namespace
