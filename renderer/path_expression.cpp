#include "path_expression.h"
#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace pl {

char vertexClassLetter(VertexClass c) { return "LDGSE"[int(c)]; }

namespace {

constexpr unsigned kAnyVertex = (1u << kVertexClasses) - 1;

int letterClass(char c) {
    switch (c) {
    case 'L': return 0;
    case 'D': return 1;
    case 'G': return 2;
    case 'S': return 3;
    case 'E': return 4;
    default: return -1;
    }
}

// Thompson's construction: a nondeterministic automaton with empty (epsilon)
// edges and at most one symbol edge per state.
struct Nfa {
    struct State {
        std::vector<int> eps;
        unsigned symbols = 0;  // bit c: the edge to `to` reads class c
        int to = -1;
    };
    std::vector<State> states;
    int add() {
        states.emplace_back();
        return int(states.size()) - 1;
    }
    void link(int a, int b) { states[size_t(a)].eps.push_back(b); }
};

struct Fragment {
    int in, out;
};

// Recursive descent over the grammar
//   alternation := sequence ('|' sequence)*
//   sequence    := repeat repeat*
//   repeat      := atom ('*' | '+' | '?')*
//   atom        := L | D | G | S | E | '.' | '(' alternation ')'
class Parser {
public:
    Parser(const std::string& text, size_t pos, Nfa& nfa) : text_(text), pos_(pos), nfa_(nfa) {}

    Fragment whole() {
        Fragment f = alternation();
        if (peek() == ')') fail("')' without '('");
        return f;
    }

private:
    char peek() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        return pos_ < text_.size() ? text_[pos_] : '\0';
    }
    [[noreturn]] void fail(const std::string& what, size_t at = std::string::npos) const {
        const size_t p = (at == std::string::npos ? pos_ : at) + 1;
        throw std::invalid_argument("path expression \"" + text_ + "\": " + what + " at position " + std::to_string(p));
    }

    Fragment alternation() {
        Fragment f = sequence();
        while (peek() == '|') {
            ++pos_;
            Fragment g = sequence();
            const int in = nfa_.add(), out = nfa_.add();
            nfa_.link(in, f.in);
            nfa_.link(in, g.in);
            nfa_.link(f.out, out);
            nfa_.link(g.out, out);
            f = {in, out};
        }
        return f;
    }

    Fragment sequence() {
        const char c = peek();
        if (c == '\0' || c == '|' || c == ')')
            fail(c == '\0' ? "the expression ends where a vertex is expected"
                           : std::string("a vertex is expected before '") + c + "'");
        Fragment f = repeat();
        for (char n = peek(); n != '\0' && n != '|' && n != ')'; n = peek()) {
            Fragment g = repeat();
            nfa_.link(f.out, g.in);
            f.out = g.out;
        }
        return f;
    }

    Fragment repeat() {
        Fragment f = atom();
        for (char c = peek(); c == '*' || c == '+' || c == '?'; c = peek()) {
            ++pos_;
            const int in = nfa_.add(), out = nfa_.add();
            nfa_.link(in, f.in);
            if (c != '+') nfa_.link(in, out);      // '*', '?': zero times
            if (c != '?') nfa_.link(f.out, f.in);  // '*', '+': again
            nfa_.link(f.out, out);
            f = {in, out};
        }
        return f;
    }

    Fragment atom() {
        const char c = peek();
        const size_t at = pos_;
        if (c == '(') {
            ++pos_;
            Fragment f = alternation();
            if (peek() != ')') fail("'(' is never closed", at);
            ++pos_;
            return f;
        }
        if (c == '*' || c == '+' || c == '?') fail(std::string("'") + c + "' follows nothing it could repeat");
        if (c == '!') fail("'!' (the complement) may only begin the expression");
        const int cls = letterClass(c);
        if (c != '.' && cls < 0)
            fail(std::string("unknown symbol '") + c + "' (expected L D G S E . | * + ? ( ) or a leading !)");
        ++pos_;
        const int in = nfa_.add(), out = nfa_.add();
        nfa_.states[size_t(in)].symbols = c == '.' ? kAnyVertex : 1u << cls;
        nfa_.states[size_t(in)].to = out;
        return {in, out};
    }

    const std::string& text_;
    size_t pos_;
    Nfa& nfa_;
};

// The states reachable from `set` by empty edges alone, sorted.
std::vector<int> closure(const Nfa& nfa, std::vector<int> set) {
    std::vector<unsigned char> seen(nfa.states.size(), 0);
    std::vector<int> stack = set;
    for (int s : set) seen[size_t(s)] = 1;
    while (!stack.empty()) {
        const int s = stack.back();
        stack.pop_back();
        for (int e : nfa.states[size_t(s)].eps)
            if (!seen[size_t(e)]) {
                seen[size_t(e)] = 1;
                set.push_back(e);
                stack.push_back(e);
            }
    }
    std::sort(set.begin(), set.end());
    return set;
}

}  // namespace

// The subset construction (Rabin-Scott): each automaton state is the set of
// NFA states the word so far can reach; the empty set is the dead state, so
// every state has all five edges and the complement just flips acceptance.
PathExpression PathExpression::parse(const std::string& text) {
    PathExpression e;
    e.text_ = text;
    size_t pos = text.find_first_not_of(" \t\r\n");
    if (pos == std::string::npos)
        throw std::invalid_argument("path expression \"" + text + "\": empty (e.g. \"L S+ D E\") at position 1");
    const bool complement = text[pos] == '!';
    if (complement) ++pos;
    Nfa nfa;
    const Fragment f = Parser(text, pos, nfa).whole();
    std::map<std::vector<int>, int> index;
    std::vector<std::vector<int>> sets{closure(nfa, {f.in})};
    index[sets[0]] = 0;
    for (size_t i = 0; i < sets.size(); ++i) {
        if (sets.size() > 4096) throw std::invalid_argument("path expression \"" + text + "\": too complex");
        std::array<int, kVertexClasses> row{};
        for (int c = 0; c < kVertexClasses; ++c) {
            std::vector<int> next;
            for (int s : sets[i])
                if (nfa.states[size_t(s)].symbols & (1u << c)) next.push_back(nfa.states[size_t(s)].to);
            next = closure(nfa, next);
            auto [it, added] = index.emplace(next, int(sets.size()));
            if (added) sets.push_back(next);
            row[size_t(c)] = it->second;
        }
        e.next_.push_back(row);
        const bool final = std::binary_search(sets[i].begin(), sets[i].end(), f.out);
        e.accept_.push_back(final != complement);
    }
    return e;
}

bool PathExpression::matches(const std::string& letters) const {
    int state = start();
    for (char c : letters) {
        const int cls = letterClass(c);
        if (cls < 0) return false;
        state = step(state, VertexClass(cls));
    }
    return accepts(state);
}

}  // namespace pl
