// Light path expressions (renderer/path_expression.h) and the vertex classes
// (renderer/path_class.h): the grammar, the complement, the one-line errors
// with the position of the problem, and each material's class.
#include <gtest/gtest.h>
#include <stdexcept>
#include "renderer/path_class.h"
#include "renderer/path_expression.h"
#include "scenes/scene_builder.h"

namespace pl {
namespace {

bool match(const std::string& expr, const std::string& path) { return PathExpression::parse(expr).matches(path); }

TEST(PathExpression, LettersAndConcatenation) {
    EXPECT_TRUE(match("L D E", "LDE"));
    EXPECT_TRUE(match("LDE", "LDE"));
    EXPECT_FALSE(match("L D E", "LGE"));
    EXPECT_FALSE(match("L D E", "LDDE"));  // the whole path must match
    EXPECT_FALSE(match("L D", "LDE"));
}

TEST(PathExpression, Operators) {
    EXPECT_TRUE(match("L . E", "LSE"));
    EXPECT_FALSE(match("L . E", "LE"));
    EXPECT_TRUE(match("L S* E", "LE"));
    EXPECT_TRUE(match("L S* E", "LSSSE"));
    EXPECT_FALSE(match("L S+ E", "LE"));
    EXPECT_TRUE(match("L S+ E", "LSSE"));
    EXPECT_TRUE(match("L S? E", "LE"));
    EXPECT_TRUE(match("L S? E", "LSE"));
    EXPECT_FALSE(match("L S? E", "LSSE"));
    EXPECT_TRUE(match("L (D|G) E", "LGE"));
    EXPECT_FALSE(match("L (D|G) E", "LSE"));
    EXPECT_TRUE(match("L (D S)+ E", "LDSDSE"));
    EXPECT_FALSE(match("L (D S)+ E", "LDSDE"));
    EXPECT_TRUE(match("L D E | L S E", "LSE"));
    EXPECT_TRUE(match("L (S|D)* E", "LSDDSE"));
    EXPECT_TRUE(match("L S** E", "LSSE"));
}

TEST(PathExpression, LectureExamples) {
    // Caustics seen directly, diffuse light seen in a mirror, SDS paths.
    EXPECT_TRUE(match("L S+ D E", "LSSDE"));
    EXPECT_FALSE(match("L S+ D E", "LDDE"));
    EXPECT_TRUE(match("L D S+ E", "LDSE"));
    EXPECT_FALSE(match("L D S+ E", "LSDE"));
    EXPECT_TRUE(match("L .* S D S .* E", "LSSDSE"));
    EXPECT_TRUE(match("L .* S D S .* E", "LDGSDSDE"));
    EXPECT_FALSE(match("L .* S D S .* E", "LSDDSE"));
}

TEST(PathExpression, ComplementIsExactlyTheOtherPaths) {
    const PathExpression e = PathExpression::parse("L S+ D E"), n = PathExpression::parse("! L S+ D E");
    // Every word over the five letters of length <= 6: exactly one of the two matches.
    const std::string letters = "LDGSE";
    std::vector<std::string> words{""};
    for (int len = 1; len <= 6; ++len) {
        std::vector<std::string> next;
        for (const std::string& w : words)
            for (char c : letters) next.push_back(w + c);
        for (const std::string& w : next) EXPECT_NE(e.matches(w), n.matches(w)) << w;
        words = next;
    }
    EXPECT_TRUE(match("!L D E", "LGE"));
    EXPECT_FALSE(match("!.*", "LDE"));
}

std::string errorOf(const std::string& expr) {
    try {
        PathExpression::parse(expr);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(PathExpression, ErrorsNameTheExpressionAndThePosition) {
    EXPECT_EQ(errorOf("L S+ (D E"), "path expression \"L S+ (D E\": '(' is never closed at position 6");
    EXPECT_EQ(errorOf("L X E"),
              "path expression \"L X E\": unknown symbol 'X' (expected L D G S E . | * + ? ( ) or a "
              "leading !) at position 3");
    EXPECT_EQ(errorOf("L D) E"), "path expression \"L D) E\": ')' without '(' at position 4");
    EXPECT_EQ(errorOf("*L"), "path expression \"*L\": '*' follows nothing it could repeat at position 1");
    EXPECT_EQ(errorOf("L | | E"), "path expression \"L | | E\": a vertex is expected before '|' at position 5");
    EXPECT_EQ(errorOf("L D !E"),
              "path expression \"L D !E\": '!' (the complement) may only begin the expression at "
              "position 5");
    EXPECT_EQ(errorOf("L ("), "path expression \"L (\": the expression ends where a vertex is expected at position 4");
    EXPECT_EQ(errorOf("  "), "path expression \"  \": empty (e.g. \"L S+ D E\") at position 1");
    EXPECT_EQ(errorOf("l d e"),
              "path expression \"l d e\": unknown symbol 'l' (expected L D G S E . | * + ? ( ) or "
              "a leading !) at position 1");
    for (const std::string& e : {errorOf("L S+ (D E"), errorOf("L X E"), errorOf("")})
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(PathExpression, TheAutomatonIsSmall) {
    // The subset construction over five letters stays tiny for lecture expressions.
    EXPECT_LE(PathExpression::parse("L .* S D S .* E").stateCount(), 16);
}

TEST(PathClass, MaterialClasses) {
    using scenes::diffuse;
    using scenes::glass;
    using scenes::mirror;
    using scenes::phong;
    EXPECT_EQ(materialClass(diffuse("white", Rgb(0.8f))), VertexClass::D);
    EXPECT_EQ(materialClass(mirror("mirror")), VertexClass::S);
    EXPECT_EQ(materialClass(glass("glass", 1.5f)), VertexClass::S);
    EXPECT_EQ(materialClass(phong("glossy floor", Rgb(0.1f), Rgb(0.7f), 90.f)), VertexClass::G);
    // A Phong lobe below the exponent threshold, or weaker than the diffuse part, is diffuse.
    EXPECT_EQ(materialClass(phong("wide", Rgb(0.1f), Rgb(0.7f), kGlossyExponent - 1.f)), VertexClass::D);
    EXPECT_EQ(materialClass(phong("at threshold", Rgb(0.1f), Rgb(0.7f), kGlossyExponent)), VertexClass::G);
    EXPECT_EQ(materialClass(phong("weak lobe", Rgb(0.6f), Rgb(0.04f), 500.f)), VertexClass::D);
    EXPECT_EQ(materialClass(phong("plate", Rgb(0.05f), Rgb(0.6f), 5000.f)), VertexClass::G);
}

}  // namespace
}  // namespace pl
