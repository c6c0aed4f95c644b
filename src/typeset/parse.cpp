#include "typeset/parse.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "base/closest_word.h"
#include "base/limits.h"
#include "typeset/symbols.h"

namespace geofig::typeset {

namespace {

// Decodes UTF-8 into code points, remembering each one's column.
struct Source {
  std::vector<char32_t> chars;
  std::vector<int> columns;
};

Source decode(const std::string& s, const std::vector<int>* byte_columns) {
  Source out;
  int column = 1;
  for (size_t i = 0; i < s.size();) {
    if (byte_columns) column = (*byte_columns)[i];
    const unsigned char c = static_cast<unsigned char>(s[i]);
    char32_t cp = c;
    size_t n = 1;
    if (c >= 0xF0) { cp = c & 0x07; n = 4; }
    else if (c >= 0xE0) { cp = c & 0x0F; n = 3; }
    else if (c >= 0xC0) { cp = c & 0x1F; n = 2; }
    for (size_t k = 1; k < n && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.chars.push_back(cp);
    out.columns.push_back(column++);
    i += n;
  }
  return out;
}

class Parser {
 public:
  Parser(const std::string& s, const std::vector<int>* byte_columns, const std::vector<std::string>* more_names)
      : src_(decode(s, byte_columns)), more_names_(more_names) {}

  std::variant<Node, ParseError> parse() {
    if (src_.chars.size() > base::kMaxLabelLength) {
      return ParseError{int(base::kMaxLabelLength) + 1,
                        "label is longer than " + std::to_string(base::kMaxLabelLength) + " characters"};
    }
    Node root;
    root.kind = Node::Kind::group;
    root.column = 1;
    const bool has_dollar = std::find(src_.chars.begin(), src_.chars.end(), U'$') != src_.chars.end();
    if (!has_dollar) {
      parse_math_list(root, /*until_brace=*/false, /*until_dollar=*/false);
    } else {
      parse_text(root);
    }
    if (error_) return *error_;
    if (pos_ < src_.chars.size()) fail(column(), std::string("unexpected '") + char(src_.chars[pos_]) + "'");
    if (error_) return *error_;
    return root;
  }

 private:
  bool at_end() const { return pos_ >= src_.chars.size(); }
  char32_t peek(size_t ahead = 0) const { return pos_ + ahead < src_.chars.size() ? src_.chars[pos_ + ahead] : 0; }
  int column() const { return pos_ < src_.columns.size() ? src_.columns[pos_] : int(src_.columns.size()) + 1; }
  void fail(int col, std::string message) {
    if (!error_) error_ = ParseError{col, std::move(message)};
  }

  // Text outside $…$: words in the text face (Latin Modern Roman by default), math between dollars.
  void parse_text(Node& out) {
    Node run;
    run.kind = Node::Kind::text;
    run.column = column();
    auto flush = [&] {
      if (!run.kids.empty()) out.kids.push_back(std::move(run));
      run = Node{};
      run.kind = Node::Kind::text;
      run.column = column();
    };
    while (!at_end() && !error_) {
      const char32_t c = peek();
      if (c == U'$') {
        flush();
        const int open = column();
        ++pos_;
        Node math;
        math.kind = Node::Kind::group;
        math.column = open;
        parse_math_list(math, false, /*until_dollar=*/true);
        if (at_end() || peek() != U'$') { fail(open, "unbalanced '$': math is not closed"); return; }
        ++pos_;
        out.kids.push_back(std::move(math));
        run.column = column();
      } else if (c == U'\\' && (peek(1) == U'$' || peek(1) == U'\\' || peek(1) == U'%' || peek(1) == U'#')) {
        push_text_char(run, peek(1));
        pos_ += 2;
      } else if (c == U'\\') {
        fail(column(), "commands outside $…$ are not supported; put the math between dollars");
        return;
      } else {
        push_text_char(run, c);
        ++pos_;
      }
    }
    flush();
  }

  void push_text_char(Node& run, char32_t c) {
    Node s;
    s.kind = Node::Kind::symbol;
    s.column = column();
    s.codepoint = c;
    s.font = FontChoice::text;
    run.kids.push_back(s);
  }

  // A math list up to '}' (not consumed), '$' (not consumed) or the end.
  void parse_math_list(Node& out, bool until_brace, bool until_dollar) {
    while (!at_end() && !error_) {
      const char32_t c = peek();
      if (c == U'}') {
        if (until_brace) return;
        fail(column(), "unbalanced '}': no '{' opens it");
        return;
      }
      if (c == U'$') {
        if (until_dollar) return;
        fail(column(), "'$' inside math");
        return;
      }
      if (c == U' ' || c == U'\t') { ++pos_; continue; }
      if (c == U'^' || c == U'_' || c == U'\'') {
        // A script with no base before it: TeX allows this, with an empty base.
        Node empty;
        empty.kind = Node::Kind::group;
        empty.column = column();
        out.kids.push_back(parse_scripts(std::move(empty)));
        continue;
      }
      if (in_degree_ && c == U']') return;
      if (in_matrix_ && (c == U'&' || (c == U'\\' && (peek(1) == U'\\' || match_command("end"))))) return;  // a cell ends
      if (c == U'\\' && (match_command("right"))) {
        if (right_allowed_) return;
        fail(column(), "\\right without \\left");
        return;
      }
      Node atom = parse_atom();
      if (error_) return;
      const char32_t n = peek();
      if (n == U'^' || n == U'_' || n == U'\'') atom = parse_scripts(std::move(atom));
      out.kids.push_back(std::move(atom));
    }
  }

  bool match_command(const char* name) const {
    size_t i = 1;
    for (const char* p = name; *p; ++p, ++i) {
      if (peek(i) != char32_t(*p)) return false;
    }
    return !std::isalpha(int(peek(i) < 128 ? peek(i) : 0));
  }

  // Primes, ^ and _ after a base.
  Node parse_scripts(Node base) {
    Node s;
    s.kind = Node::Kind::scripts;
    s.column = base.column;
    Node sub, sup;
    sup.kind = Node::Kind::group;
    sup.column = column();
    while (!at_end() && !error_) {
      const char32_t c = peek();
      if (c == U'\'') {
        if (s.has_sup && !sup.kids.empty() && sup.kids.back().codepoint != U'′') {
          fail(column(), "a prime after a superscript; write the primes first, as in P'^2");
          break;
        }
        Node p;
        p.kind = Node::Kind::symbol;
        p.column = column();
        p.codepoint = U'′';
        sup.kids.push_back(p);
        s.has_sup = true;
        ++pos_;
      } else if (c == U'^') {
        const int col = column();
        ++pos_;
        if (s.has_sup && (sup.kids.empty() || sup.kids.back().codepoint != U'′')) {
          fail(col, "double superscript");
          break;
        }
        Node arg = parse_argument("^");
        if (arg.kind == Node::Kind::group) {
          for (auto& k : arg.kids) sup.kids.push_back(std::move(k));
        } else {
          sup.kids.push_back(std::move(arg));
        }
        s.has_sup = true;
      } else if (c == U'_') {
        const int col = column();
        ++pos_;
        if (s.has_sub) {
          fail(col, "double subscript");
          break;
        }
        sub = parse_argument("_");
        s.has_sub = true;
      } else {
        break;
      }
    }
    s.kids.push_back(std::move(base));
    if (s.has_sub) s.kids.push_back(std::move(sub));
    if (s.has_sup) s.kids.push_back(std::move(sup));
    return s;
  }

  // The argument of a command or script: a braced group or one atom.
  Node parse_argument(const char* after) {
    while (peek() == U' ') ++pos_;
    if (at_end() || peek() == U'}' || peek() == U'$') {
      fail(column(), std::string("missing argument after ") + after);
      return Node{};
    }
    return parse_atom();
  }

  Node parse_group() {
    const int open = column();
    ++pos_;  // '{'
    Node g;
    g.kind = Node::Kind::group;
    g.column = open;
    const bool saved = in_degree_;
    in_degree_ = false;  // a ']' in braces inside \sqrt[…] is a bracket
    parse_math_list(g, true, false);
    in_degree_ = saved;
    if (error_) return g;
    if (at_end() || peek() != U'}') {
      fail(open, "unbalanced '{': no '}' closes it");
      return g;
    }
    ++pos_;
    return g;
  }

  Node symbol(char32_t cp, AtomClass k, int col) {
    Node s;
    s.kind = Node::Kind::symbol;
    s.column = col;
    s.codepoint = cp;
    s.klass = k;
    return s;
  }

  // Every level of nesting — a group, a command's argument, a script, a
  // fraction, \left…\right — is an atom, so counting here bounds the parser's
  // recursion, and with it the layout's (which walks the same tree).
  Node parse_atom() {
    const int col = column();
    if (depth_ >= base::kMaxLabelNesting) {
      fail(col, "label nested deeper than " + std::to_string(base::kMaxLabelNesting));
      return Node{};
    }
    ++depth_;
    Node atom = parse_unnested_atom(col);
    --depth_;
    return atom;
  }

  Node parse_unnested_atom(int col) {
    const char32_t c = peek();
    if (c == U'{') return parse_group();
    if (c == U'\\') return parse_command();
    ++pos_;
    if ((c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z')) return symbol(styled_letter(c, alphabet_), AtomClass::ord, col);
    if (c >= U'0' && c <= U'9') {
      return symbol(alphabet_ == Alphabet::italic ? c : styled_letter(c, alphabet_), AtomClass::ord, col);
    }
    if (auto s = math_character(c)) return symbol(s->codepoint, s->klass, col);
    if (c >= 0x80) return symbol(c, AtomClass::ord, col);  // any other Unicode character, as is
    fail(col, std::string("unexpected '") + char(c) + "' in math");
    return Node{};
  }

  std::string read_command_name() {
    ++pos_;  // backslash
    std::string name;
    if (at_end()) return name;
    if (!std::isalpha(int(peek() < 128 ? peek() : 0))) {
      name.push_back(char(peek()));
      ++pos_;
      return name;
    }
    while (!at_end() && peek() < 128 && std::isalpha(int(peek()))) name.push_back(char(src_.chars[pos_++]));
    return name;
  }

  // The characters of a \text argument, in the text face.
  static void in_text_face(Node& n) {
    if (n.kind == Node::Kind::symbol) n.font = FontChoice::text;
    for (Node& k : n.kids) in_text_face(k);
  }

  Node styled_argument(Alphabet a, const std::string& name) {
    const Alphabet saved = alphabet_;
    alphabet_ = a;
    Node arg = parse_argument(("\\" + name).c_str());
    alphabet_ = saved;
    return arg;
  }

  std::optional<char32_t> parse_delimiter(const char* after) {
    while (peek() == U' ') ++pos_;
    const int col = column();
    std::string token;
    if (peek() == U'\\') {
      token = "\\" + read_command_name();
    } else if (!at_end()) {
      token = std::string(1, char(peek()));
      ++pos_;
    }
    auto d = delimiter(token);
    if (!d) fail(col, std::string("'") + token + "' after " + after + " is not a delimiter");
    return d;
  }

  Node parse_command() {
    const int col = column();
    const std::string name = read_command_name();
    if (name.empty()) {
      fail(col, "a lone backslash");
      return Node{};
    }
    if (auto s = command_symbol(name)) {
      const bool greek = (s->codepoint >= U'α' && s->codepoint <= U'ω') || (s->codepoint >= U'Α' && s->codepoint <= U'Ω') ||
                         s->codepoint == U'ϵ' || s->codepoint == U'ϑ' || s->codepoint == U'ϕ' || s->codepoint == U'ϱ' ||
                         s->codepoint == U'ϖ';
      return symbol(greek ? styled_letter(s->codepoint, alphabet_) : s->codepoint, s->klass, col);
    }
    if (auto em = space_em(name)) {
      Node sp;
      sp.kind = Node::Kind::space;
      sp.column = col;
      sp.em = *em;
      return sp;
    }
    if (auto a = accent(name)) {
      Node acc;
      acc.kind = Node::Kind::accent;
      acc.column = col;
      acc.codepoint = a->codepoint;
      acc.accent_width = a->width;
      acc.kids.push_back(parse_argument(("\\" + name).c_str()));
      return acc;
    }
    if (auto a = alphabet_command(name)) {
      Node g = styled_argument(a->alphabet, name);
      if (a->operator_name) g.klass = AtomClass::op;
      if (a->text_face) in_text_face(g);
      return g;
    }
    if (is_operator_name(name)) {
      Node g;
      g.kind = Node::Kind::group;
      g.column = col;
      g.klass = AtomClass::op;
      for (char ch : name) g.kids.push_back(symbol(char32_t(ch), AtomClass::ord, col));
      return g;
    }
    for (const auto& [n, build] : kStructures) {
      if (name == n) return (this->*build)(col, name);
    }
    std::string message = "unknown command \\" + name;
    if (const std::string guess = closest_command(name); !guess.empty()) message += "; did you mean \\" + guess + "?";
    fail(col, message);
    return Node{};
  }

  // Of the names every branch of parse_command knows, the one a misspelt
  // command most likely meant: one edit away for a name of up to four
  // letters, two for a longer one (a short name is near too many others).
 public:
  // Every command name the parser knows, sorted.
  static std::vector<std::string_view> command_names() {
    std::vector<std::string_view> names = known_symbol_commands();
    for (const auto& [n, build] : kStructures) names.push_back(n);
    names.push_back("right");
    names.push_back("end");
    std::sort(names.begin(), names.end());  // ties: the first in alphabetical order
    return names;
  }

  std::string closest_command(const std::string& name) const {
    const std::vector<std::string_view> known = command_names();
    std::vector<std::string> names(known.begin(), known.end());
    if (more_names_) names.insert(names.end(), more_names_->begin(), more_names_->end());
    std::sort(names.begin(), names.end());  // ties: the first in alphabetical order
    return base::closest_word(name, names, name.size() <= 4 ? 1 : 2);
  }

 private:

  Node parse_fraction(int col, const std::string& name) {
    Node f;
    f.kind = Node::Kind::fraction;
    f.column = col;
    f.kids.push_back(parse_argument(("\\" + name).c_str()));
    if (!error_) f.kids.push_back(parse_argument(("\\" + name + "{…}").c_str()));
    if (name == "frac") return f;
    // \dfrac and \tfrac: amsmath's {\displaystyle\frac…} and {\textstyle\frac…}
    Node styled;
    styled.kind = Node::Kind::styled;
    styled.column = col;
    styled.forced_style = name == "dfrac" ? ForcedStyle::display : ForcedStyle::text;
    styled.kids.push_back(std::move(f));
    return styled;
  }

  Node parse_radical(int col, const std::string&) {
    Node r;
    r.kind = Node::Kind::radical;
    r.column = col;
    std::optional<Node> degree;
    while (peek() == U' ') ++pos_;
    if (peek() == U'[') {  // \sqrt[3]{x}: the degree, up to the matching ']'
      const int open = column();
      ++pos_;
      Node d;
      d.kind = Node::Kind::group;
      d.column = open;
      const bool saved = in_degree_;
      in_degree_ = true;
      parse_math_list(d, false, false);
      in_degree_ = saved;
      if (error_) return r;
      if (peek() != U']') {
        fail(open, "unbalanced '[': no ']' closes the root's degree");
        return r;
      }
      ++pos_;
      degree = std::move(d);
    }
    r.kids.push_back(parse_argument("\\sqrt"));
    if (degree) r.kids.push_back(std::move(*degree));
    return r;
  }

  Node parse_overline(int col, const std::string&) {
    Node o;
    o.kind = Node::Kind::overline;
    o.column = col;
    o.kids.push_back(parse_argument("\\overline"));
    return o;
  }

  Node parse_begin(int col, const std::string&) { return parse_matrix(col); }

  Node parse_left(int col, const std::string&) {
    Node d;
    d.kind = Node::Kind::delimited;
    d.column = col;
    d.klass = AtomClass::inner;
    const auto open = parse_delimiter("\\left");
    if (error_) return d;
    d.codepoint = *open;
    Node body;
    body.kind = Node::Kind::group;
    body.column = column();
    const bool saved = right_allowed_;
    right_allowed_ = true;
    parse_math_list(body, false, false);
    right_allowed_ = saved;
    if (error_) return d;
    if (at_end() || !match_command("right")) {
      fail(col, "\\left without \\right");
      return d;
    }
    read_command_name();
    const auto close = parse_delimiter("\\right");
    if (error_) return d;
    d.right = *close;
    d.kids.push_back(std::move(body));
    return d;
  }

  // Commands that build structure, each with its own parser.
  using Structure = Node (Parser::*)(int, const std::string&);
  static constexpr std::pair<std::string_view, Structure> kStructures[] = {
      {"frac", &Parser::parse_fraction},   {"dfrac", &Parser::parse_fraction}, {"tfrac", &Parser::parse_fraction},
      {"sqrt", &Parser::parse_radical},    {"overline", &Parser::parse_overline},
      {"begin", &Parser::parse_begin},     {"left", &Parser::parse_left},
  };

  // `{name}` after \begin or \end.
  std::string environment_name(const char* after) {
    while (peek() == U' ') ++pos_;
    std::string env;
    if (peek() != U'{') {
      fail(column(), std::string("expected {matrix} after ") + after);
      return env;
    }
    ++pos_;
    while (!at_end() && peek() != U'}' && peek() < 128) env.push_back(char(src_.chars[pos_++]));
    if (peek() != U'}') {
      fail(column(), std::string("unclosed environment name after ") + after);
      return env;
    }
    ++pos_;
    return env;
  }

  // \begin{matrix|pmatrix|bmatrix|vmatrix} cells & … \\ rows \end{…}: a
  // matrix node, inside \left( \right) and the like for the bracketed ones.
  Node parse_matrix(int col) {
    const std::string env = environment_name("\\begin");
    if (error_) return Node{};
    static const std::pair<const char*, std::pair<char32_t, char32_t>> kEnvironments[] = {
        {"matrix", {0, 0}}, {"pmatrix", {U'(', U')'}}, {"bmatrix", {U'[', U']'}}, {"vmatrix", {U'|', U'|'}}};
    const std::pair<char32_t, char32_t>* fences = nullptr;
    for (const auto& [n, f] : kEnvironments) {
      if (env == n) fences = &f;
    }
    if (!fences) {
      fail(col, "unknown environment '" + env + "' (matrix, pmatrix, bmatrix, vmatrix)");
      return Node{};
    }
    Node m;
    m.kind = Node::Kind::matrix;
    m.column = col;
    m.klass = AtomClass::inner;
    Node row;
    row.kind = Node::Kind::group;
    const bool saved = in_matrix_;
    in_matrix_ = true;
    for (;;) {
      Node cell;
      cell.kind = Node::Kind::group;
      cell.column = column();
      parse_math_list(cell, false, false);
      if (error_) break;
      row.kids.push_back(std::move(cell));
      if (at_end()) {
        fail(col, "\\begin{" + env + "} without \\end{" + env + "}");
        break;
      }
      if (peek() == U'&') {
        ++pos_;
        continue;
      }
      if (peek(1) == U'\\') {  // \\: the next row
        pos_ += 2;
        m.kids.push_back(std::move(row));
        row = Node{};
        row.kind = Node::Kind::group;
        continue;
      }
      read_command_name();  // \end
      if (environment_name("\\end") != env && !error_) fail(col, "\\begin{" + env + "} ended by another environment");
      break;
    }
    in_matrix_ = saved;
    if (!row.kids.empty()) m.kids.push_back(std::move(row));
    if (error_ || !fences->first) return m;
    Node d;
    d.kind = Node::Kind::delimited;
    d.column = col;
    d.klass = AtomClass::inner;
    d.codepoint = fences->first;
    d.right = fences->second;
    Node body;
    body.kind = Node::Kind::group;
    body.column = col;
    body.kids.push_back(std::move(m));
    d.kids.push_back(std::move(body));
    return d;
  }

  Source src_;
  const std::vector<std::string>* more_names_;
  size_t pos_ = 0;
  bool in_matrix_ = false;
  bool in_degree_ = false;  // inside \sqrt[…]: a ']' ends the list
  Alphabet alphabet_ = Alphabet::italic;
  bool right_allowed_ = false;
  int depth_ = 0;
  std::optional<ParseError> error_;
};

}  // namespace

std::variant<Node, ParseError> parse_label(const std::string& source, const std::vector<int>* byte_columns,
                                           const std::vector<std::string>* more_names) {
  return Parser(source, byte_columns, more_names).parse();
}

bool is_known_command(std::string_view name) {
  const auto names = Parser::command_names();
  return std::binary_search(names.begin(), names.end(), name);
}

}  // namespace geofig::typeset
