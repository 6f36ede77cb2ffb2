// Light path expressions (Heckbert 1990): a path x0 .. xk is the word
// L c1 .. c_{k-1} E over the alphabet L (light), D (diffuse), G (glossy),
// S (specular), E (eye), one letter per vertex (path_class.h), and an
// expression is a regular expression over these five letters:
//   L D G S E   the vertex class        .     any one vertex
//   a b         a followed by b         a|b   a or b
//   a*  a+  a?  zero or more, one or more, zero or one a
//   ( )         grouping                !     (leading) every path NOT matched
// Whitespace is ignored; the whole path must match ("L S+ D E": caustics
// seen directly). The expression is compiled once into a deterministic
// automaton over the five letters, so a match costs one table step per vertex.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace pl {

// The five vertex classes, as automaton symbols.
enum class VertexClass : unsigned char { L, D, G, S, E };
constexpr int kVertexClasses = 5;
char vertexClassLetter(VertexClass c);

class PathExpression {
public:
    // Throws std::invalid_argument with one line naming the expression and the
    // (1-based) position of the problem.
    static PathExpression parse(const std::string& text);

    const std::string& text() const { return text_; }
    // Automaton walk, one symbol at a time: state = step(state, c); accepts(state).
    int start() const { return 0; }
    int step(int state, VertexClass c) const { return next_[size_t(state)][size_t(c)]; }
    bool accepts(int state) const { return accept_[size_t(state)] != 0; }
    // A whole word of letters "LDSE" (tests, the inspector).
    bool matches(const std::string& letters) const;
    int stateCount() const { return int(next_.size()); }

private:
    std::string text_;
    std::vector<std::array<int, kVertexClasses>> next_;  // complete: every state has every edge
    std::vector<unsigned char> accept_;
};

}  // namespace pl
