#include "vlp/common/toml_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "vlp/common/error.h"

namespace vlp {
namespace {

enum class Color { kRed, kBlue };

std::string ErrorOf(const std::string& text, void (*read)(const TomlTable&)) {
  try {
    read(TomlDocument::Parse(text, "f.toml").Root());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TomlReader, ReadsEveryKindOfValue) {
  const TomlDocument doc = TomlDocument::Parse(
      "n = 3\nx = 2.5\ny = 4\ns = \"a\"\nb = true\nc = \"blue\"\nv = [1, 2.0, 3]\n"
      "[t]\nk = 1\n[[e]]\nid = 1\n[[e]]\nid = 2\n",
      "f.toml");
  const TomlTable root = doc.Root();
  EXPECT_EQ(root.Integer("n"), 3);
  EXPECT_EQ(root.Number("x"), 2.5);
  EXPECT_EQ(root.Number("y"), 4.0);  // an integer is a number
  EXPECT_EQ(root.String("s"), "a");
  EXPECT_TRUE(root.Bool("b"));
  EXPECT_EQ(root.Choice<Color>("c", {{"red", Color::kRed}, {"blue", Color::kBlue}}), Color::kBlue);
  EXPECT_EQ(root.Numbers("v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(root.Table("t").Integer("k"), 1);
  const auto e = root.TableArray("e");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].Integer("id"), 2);
  EXPECT_FALSE(root.OptionalInteger("absent"));
  EXPECT_NO_THROW(root.Finish());
}

TEST(TomlReader, ProblemsAreOneLineWithFileLineTableAndKey) {
  EXPECT_EQ(ErrorOf("n = 2.0\n", [](const TomlTable& t) { t.Integer("n"); }),
            "f.toml:1: n: must be an integer, not a float");
  // A huge float never reaches an integer cast.
  EXPECT_EQ(ErrorOf("n = 1e300\n", [](const TomlTable& t) { t.Integer("n"); }),
            "f.toml:1: n: must be an integer, not a float");
  EXPECT_EQ(ErrorOf("\n[psd]\nx = 7\n", [](const TomlTable& t) { t.Table("psd").Integer("x", 0, 5); }),
            "f.toml:3: [psd] x: 7 must be in 0..5");
  EXPECT_EQ(ErrorOf("[psd]\n", [](const TomlTable& t) { t.Table("psd").Number("x"); }),
            "f.toml:1: [psd] x: missing");
  EXPECT_EQ(ErrorOf("x = nan\n", [](const TomlTable& t) { t.Number("x"); }), "f.toml:1: x: must be finite");
  EXPECT_EQ(ErrorOf("x = \"1\"\n", [](const TomlTable& t) { t.Number("x"); }), "f.toml:1: x: must be a number");
  EXPECT_EQ(ErrorOf("c = \"green\"\n",
                    [](const TomlTable& t) { t.Choice<Color>("c", {{"red", Color::kRed}, {"blue", Color::kBlue}}); }),
            "f.toml:1: c: 'green' is not one of red, blue");
  EXPECT_EQ(ErrorOf("[[e]]\nid = 1\n[[e]]\nid = 1\nextra = 2\n",
                    [](const TomlTable& t) {
                      for (const TomlTable& e : t.TableArray("e")) {
                        e.Integer("id");
                        e.Finish();
                      }
                    }),
            "f.toml:5: [e #2] extra: unknown key");
  EXPECT_EQ(ErrorOf("v = [1, 2]\n", [](const TomlTable& t) { t.Numbers("v", 3); }),
            "f.toml:1: v: must be an array of 3 numbers");
}

TEST(TomlReader, UnknownKeysAreRefusedOnlyAtFinish) {
  const TomlDocument doc = TomlDocument::Parse("a = 1\nb = 2\n", "f.toml");
  const TomlTable root = doc.Root();
  root.Integer("a");
  try {
    root.Finish();
    FAIL() << "unknown key accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "f.toml:2: b: unknown key");
  }
}

TEST(TomlReader, DuplicateKeysAndBadSyntaxAreParseErrors) {
  EXPECT_THROW(TomlDocument::Parse("a = 1\na = 2\n", "f.toml"), Error);
  try {
    TomlDocument::Parse("a = 1\nb = \n", "f.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.toml:2: not valid TOML: ", 0), 0u) << e.what();
  }
}

TEST(TomlReader, RenamedKeysReadEitherNameButNotBoth) {
  const TomlDocument old_doc = TomlDocument::Parse("size_x_mm = 9\n", "f.toml");
  EXPECT_STREQ(old_doc.Root().Renamed("length_x_mm", "size_x_mm"), "size_x_mm");
  const TomlDocument new_doc = TomlDocument::Parse("length_x_mm = 9\n", "f.toml");
  EXPECT_STREQ(new_doc.Root().Renamed("length_x_mm", "size_x_mm"), "length_x_mm");
  EXPECT_EQ(ErrorOf("length_x_mm = 9\nsize_x_mm = 9\n",
                    [](const TomlTable& t) { t.Renamed("length_x_mm", "size_x_mm"); }),
            "f.toml:2: size_x_mm: renamed length_x_mm; give only length_x_mm");
}

TEST(TomlReader, LoadNamesAMissingFile) {
  try {
    TomlDocument::Load("/nonexistent/r.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/r.toml: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace vlp
