// core/toml_guard.h: the depth bound (issue 14, defect 5.4) and the characters toml++ 3.3.0 cannot
// classify (defect 5.15), found by fuzzing (docs/fuzzing.md).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/glass.h"
#include "core/scene.h"
#include "core/toml_guard.h"

namespace vitrail {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_toml(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string dotted(int parts) {
  std::string key = "a";
  for (int i = 1; i < parts; ++i) key += ".a";
  return key;
}

// Tables and arrays below the root on the deepest path, walked on toml++'s own tree.
int tree_depth(const toml::node& n) {
  int deepest = 0;
  const auto visit = [&](const toml::node& v) {
    if (v.is_table() || v.is_array()) deepest = std::max(deepest, 1 + tree_depth(v));
  };
  if (const toml::table* t = n.as_table())
    for (auto&& [k, v] : *t) visit(v);
  if (const toml::array* a = n.as_array())
    for (const toml::node& v : *a) visit(v);
  return deepest;
}

TEST(TomlGuard, SixtyThousandDottedPartsAreRefusedBeforeToml) {
  const std::string e = error_of("site = 1\n" + dotted(60000) + " = 1\n");
  EXPECT_NE(e.find("t.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("nests deeper than 64 levels"), std::string::npos) << e;
}

TEST(TomlGuard, DeepHeadersAreRefused) {
  EXPECT_NE(error_of("[" + dotted(60000) + "]\nx = 1\n").find("t.toml:1:"), std::string::npos);
  EXPECT_NE(error_of("[[" + dotted(60000) + "]]\n").find("nests deeper"), std::string::npos);
}

// The depth counted is toml++'s own: the deepest document accepted is exactly kMaxTomlDepth deep.
TEST(TomlGuard, TheBoundIsTheTreeDepth) {
  const struct {
    std::string at_limit, over;
  } cases[] = {
      {dotted(kMaxTomlDepth + 1) + " = 1", dotted(kMaxTomlDepth + 2) + " = 1"},
      {"[" + dotted(kMaxTomlDepth - 1) + "]\nb.c = 1", "[" + dotted(kMaxTomlDepth - 1) + "]\nb.c.d = 1"},
      {"[[" + dotted(kMaxTomlDepth - 1) + "]]\nb = 1", "[[" + dotted(kMaxTomlDepth) + "]]\nb = 1"},
      {"x = " + std::string(kMaxTomlDepth, '[') + std::string(kMaxTomlDepth, ']'),
       "x = " + std::string(kMaxTomlDepth + 1, '[') + std::string(kMaxTomlDepth + 1, ']')},
      {"[t]\nx = {a = [{b.c = 1}], d = 2}", ""},
  };
  for (const auto& c : cases) {
    const toml::table doc = parse_toml(c.at_limit, "t.toml");
    if (!c.over.empty()) {
      EXPECT_EQ(tree_depth(doc), kMaxTomlDepth) << c.at_limit.substr(0, 80);
      EXPECT_NE(error_of(c.over).find("nests deeper"), std::string::npos) << c.over.substr(0, 80);
    } else {
      EXPECT_EQ(tree_depth(doc), 5);
    }
  }
  // Siblings do not add up: two keys of 40 parts in one inline table are 40 deep, not 79.
  EXPECT_EQ(error_of("x = {" + dotted(40) + " = 1, b." + dotted(39) + " = 2}"), "");
}

// Dots and brackets inside strings and comments, and floats, are not nesting.
TEST(TomlGuard, StringsCommentsAndNumbersDoNotCount) {
  const std::string many_dots(500, '.');
  const std::string text = "\"" + many_dots + "\" = '[[[" + many_dots + "'\n# " + dotted(500) +
                           "\nm = \"\"\"\n" + dotted(500) + "\"\"\"\nl = '''" + dotted(500) + "'''\nf = [" +
                           [] {
                             std::string floats;
                             for (int i = 0; i < 500; ++i) floats += "1.5, ";
                             return floats;
                           }() +
                           "2.5]\nq = \"a\\\".b\"\n";
  EXPECT_EQ(error_of(text), "");
  EXPECT_EQ(parse_toml(text, "t.toml")["l"].value<std::string>()->size(), 999u);
}

// U+FEC4 (the reproducer of 5.15) and é as bare keys reach toml++'s __builtin_unreachable; both are
// refused at their own line and column, before toml++ runs.
TEST(TomlGuard, NonAsciiOutsideStringsIsRefused) {
  EXPECT_EQ(error_of("x = 1\n  \xEF\xBB\x84 = 1\n"),
            "t.toml:2:3: character U+FEC4 outside a string or comment (TOML allows only ASCII there: quote the key or the text)");
  EXPECT_NE(error_of("ab\xC3\xA9 = 1").find("t.toml:1:3: character U+00E9"), std::string::npos);
  EXPECT_NE(error_of("x = tr\xC3\xA9").find("U+00E9"), std::string::npos);
  EXPECT_NE(error_of("x = 1 \xFF").find("byte 0xFF"), std::string::npos);
}

// The fuzzer's reproducer of CI stop 17: a quote inside a number is not a string, so the U+FEC4 after
// it is refused rather than handed to toml++ (which classified it and reached __builtin_unreachable).
TEST(TomlGuard, AQuoteInsideATokenDoesNotOpenAString) {
  EXPECT_EQ(error_of("# expect:  (5.5)\nsite = 19'9\xEF\xBB\x84-T07:2732:00Z\"st-vi\x9Dlass = \"clear-float\"\n"),
            "t.toml:2:12: character U+FEC4 outside a string or comment (TOML allows only ASCII there: quote the key or the text)");
  EXPECT_NE(error_of("x = ab\"\xC3\xA9\"").find("U+00E9"), std::string::npos);
  EXPECT_NE(error_of("c = [0.0, 2.'\xC3\xA9]").find("t.toml:1:14: character U+00E9"), std::string::npos);
  EXPECT_EQ(error_of("a.\"b\" = [\"c\",'d']\n[\"e\".'f']\ng = {h='i'}\n"), "");
  // The fuzzer's reproducer of this session's CI run: "1[" is one token to toml++, so the quote after
  // its bracket opens no string and the U+00E9 after it is refused; it reached __builtin_unreachable
  // in toml++ 3.3.0's is_non_ascii_horizontal_whitespace, which has no case for U+00A1..U+0499.
  EXPECT_NE(error_of("facing_azimlasses =1[\"XX\xC3\xA9XX\", \"copper\"]\n").find("t.toml:1:25: character U+00E9"),
            std::string::npos);
  EXPECT_NE(error_of("x = 1{\"\xC3\xA9\"}").find("U+00E9"), std::string::npos);
  EXPECT_EQ(error_of("x = [[\"\xC3\xA9\"], {a = \"\xC3\xA9\"}]\ny = {b = [\"\xC3\xA9\"]}\n"), "");
}

TEST(TomlGuard, NonAsciiAfterAMultiLineBackslashIsRefused) {
  EXPECT_NE(error_of("x = \"\"\"\\\n  \xC3\xA9t\xC3\xA9\"\"\"").find("t.toml:2:3: character U+00E9 after a backslash"),
            std::string::npos);
  EXPECT_NE(error_of("x = \"\"\"\\\xEF\xBB\x84\"\"\"").find("U+FEC4 after a backslash"), std::string::npos);
}

// Where toml++ does not classify characters, non-ASCII text is kept as written.
TEST(TomlGuard, NonAsciiInStringsAndCommentsIsKept) {
  const std::string text = "\xEF\xBB\xBF# Cath\xC3\xA9" "drale \xEF\xBB\x84\nname = \"Cath\xC3\xA9" "drale\"\n"
                           "\"cl\xC3\xA9\" = 'l\xC3\xA9'\nm = \"\"\"\n\xC3\xA9\\n\xEF\xBB\x84\"\"\"\nk = '''\\\n\xC3\xA9'''\n";
  const toml::table doc = parse_toml(text, "t.toml");
  EXPECT_EQ(*doc["name"].value<std::string>(), "Cath\xC3\xA9" "drale");
  EXPECT_EQ(*doc["cl\xC3\xA9"].value<std::string>(), "l\xC3\xA9");
  EXPECT_EQ(*doc["m"].value<std::string>(), "\xC3\xA9\n\xEF\xBB\x84");
}

// The loaders go through the guard: a scene and a glass file with a deep key fail as InputErrors.
TEST(TomlGuard, SceneAndGlassLoadersAreGuarded) {
  const std::string deep = "site = \"st-vitus\"\n" + dotted(60000) + " = 1\n";
  EXPECT_THROW(parse_scene(deep, "deep.toml"), InputError);
  EXPECT_THROW(parse_glass_toml("name = \"x\"\n" + dotted(60000) + " = 1\n", "deep.toml"), InputError);
  try {
    parse_scene("\xEF\xBB\x84 = 1\n", "fec4.toml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fec4.toml:1:1: character U+FEC4", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace vitrail
