#include "typeset/symbols.h"

#include <unordered_map>

namespace geofig::typeset {

namespace {

using C = AtomClass;

const std::unordered_map<std::string_view, Symbol>& table() {
  static const std::unordered_map<std::string_view, Symbol> t = {
      // Greek, lower case (made italic by styled_letter) and upper case (upright, as in TeX)
      {"alpha", {U'α', C::ord}}, {"beta", {U'β', C::ord}}, {"gamma", {U'γ', C::ord}}, {"delta", {U'δ', C::ord}},
      {"epsilon", {U'ϵ', C::ord}}, {"varepsilon", {U'ε', C::ord}}, {"zeta", {U'ζ', C::ord}},
      {"eta", {U'η', C::ord}}, {"theta", {U'θ', C::ord}}, {"vartheta", {U'ϑ', C::ord}}, {"iota", {U'ι', C::ord}},
      {"kappa", {U'κ', C::ord}}, {"lambda", {U'λ', C::ord}}, {"mu", {U'μ', C::ord}}, {"nu", {U'ν', C::ord}},
      {"xi", {U'ξ', C::ord}}, {"pi", {U'π', C::ord}}, {"varpi", {U'ϖ', C::ord}}, {"rho", {U'ρ', C::ord}},
      {"varrho", {U'ϱ', C::ord}}, {"sigma", {U'σ', C::ord}}, {"varsigma", {U'ς', C::ord}}, {"tau", {U'τ', C::ord}},
      {"upsilon", {U'υ', C::ord}}, {"phi", {U'ϕ', C::ord}}, {"varphi", {U'φ', C::ord}}, {"chi", {U'χ', C::ord}},
      {"psi", {U'ψ', C::ord}}, {"omega", {U'ω', C::ord}},
      {"Gamma", {U'Γ', C::ord}}, {"Delta", {U'Δ', C::ord}}, {"Theta", {U'Θ', C::ord}}, {"Lambda", {U'Λ', C::ord}},
      {"Xi", {U'Ξ', C::ord}}, {"Pi", {U'Π', C::ord}}, {"Sigma", {U'Σ', C::ord}}, {"Upsilon", {U'Υ', C::ord}},
      {"Phi", {U'Φ', C::ord}}, {"Psi", {U'Ψ', C::ord}}, {"Omega", {U'Ω', C::ord}},
      // binary operators
      {"times", {U'×', C::bin}}, {"cdot", {U'⋅', C::bin}}, {"oplus", {U'⊕', C::bin}}, {"ominus", {U'⊖', C::bin}},
      {"boxplus", {U'⊞', C::bin}}, {"boxminus", {U'⊟', C::bin}}, {"odot", {U'⊙', C::bin}},
      {"otimes", {U'⊗', C::bin}}, {"circ", {U'∘', C::bin}}, {"vee", {U'∨', C::bin}}, {"wedge", {U'∧', C::bin}},
      {"pm", {U'±', C::bin}}, {"mp", {U'∓', C::bin}}, {"cap", {U'∩', C::bin}}, {"cup", {U'∪', C::bin}},
      {"setminus", {U'∖', C::bin}}, {"ast", {U'∗', C::bin}}, {"star", {U'⋆', C::bin}},
      // relations
      {"perp", {U'⟂', C::rel}}, {"parallel", {U'∥', C::rel}}, {"in", {U'∈', C::rel}}, {"notin", {U'∉', C::rel}},
      {"ni", {U'∋', C::rel}}, {"subset", {U'⊂', C::rel}}, {"subseteq", {U'⊆', C::rel}},
      {"mapsto", {U'↦', C::rel}}, {"to", {U'→', C::rel}}, {"rightarrow", {U'→', C::rel}},
      {"leftarrow", {U'←', C::rel}}, {"Rightarrow", {U'⇒', C::rel}}, {"leftrightarrow", {U'↔', C::rel}},
      {"leq", {U'≤', C::rel}}, {"le", {U'≤', C::rel}}, {"geq", {U'≥', C::rel}}, {"ge", {U'≥', C::rel}},
      {"neq", {U'≠', C::rel}}, {"ne", {U'≠', C::rel}}, {"approx", {U'≈', C::rel}}, {"equiv", {U'≡', C::rel}},
      {"sim", {U'∼', C::rel}}, {"simeq", {U'≃', C::rel}}, {"cong", {U'≅', C::rel}}, {"mid", {U'∣', C::rel}},
      // ordinary symbols
      {"#", {U'#', C::ord}}, {"%", {U'%', C::ord}}, {"&", {U'&', C::ord}}, {"_", {U'_', C::ord}},
      {"infty", {U'∞', C::ord}}, {"partial", {U'∂', C::ord}}, {"nabla", {U'∇', C::ord}},
      {"emptyset", {U'∅', C::ord}}, {"prime", {U'′', C::ord}}, {"top", {U'⊤', C::ord}}, {"bot", {U'⊥', C::ord}},
      {"ell", {U'ℓ', C::ord}}, {"hbar", {U'ℏ', C::ord}}, {"forall", {U'∀', C::ord}}, {"exists", {U'∃', C::ord}}, {"neg", {U'¬', C::ord}},
      {"ldots", {U'…', C::inner}}, {"cdots", {U'⋯', C::inner}}, {"dots", {U'…', C::inner}},
      // delimiters
      {"{", {U'{', C::open}}, {"}", {U'}', C::close}}, {"lbrace", {U'{', C::open}}, {"rbrace", {U'}', C::close}},
      {"|", {U'‖', C::ord}}, {"Vert", {U'‖', C::ord}}, {"vert", {U'|', C::ord}},
      {"lVert", {U'‖', C::open}}, {"rVert", {U'‖', C::close}}, {"lvert", {U'|', C::open}}, {"rvert", {U'|', C::close}},
      {"langle", {U'⟨', C::open}}, {"rangle", {U'⟩', C::close}},
      {"lceil", {U'⌈', C::open}}, {"rceil", {U'⌉', C::close}}, {"lfloor", {U'⌊', C::open}}, {"rfloor", {U'⌋', C::close}},
      // large operators, at text size
      {"sum", {U'∑', C::op}}, {"prod", {U'∏', C::op}}, {"int", {U'∫', C::op}},
  };
  return t;
}

constexpr std::pair<std::string_view, Accent> kAccents[] = {
    {"vec", {U'\u20D7', AccentWidth::fixed}},  // combining right arrow above, the notes' vector arrow
    {"hat", {U'\u0302', AccentWidth::fixed}},     {"bar", {U'\u0304', AccentWidth::fixed}},
    {"tilde", {U'\u0303', AccentWidth::fixed}},   {"dot", {U'\u0307', AccentWidth::fixed}},
    {"ddot", {U'\u0308', AccentWidth::fixed}},    {"check", {U'\u030C', AccentWidth::fixed}},
    {"acute", {U'\u0301', AccentWidth::fixed}},   {"grave", {U'\u0300', AccentWidth::fixed}},
    {"breve", {U'\u0306', AccentWidth::fixed}},
    {"widehat", {U'\u0302', AccentWidth::widest_within}}, {"widetilde", {U'\u0303', AccentWidth::widest_within}},
    {"overrightarrow", {U'\u20D7', AccentWidth::cover}}, {"overleftarrow", {U'\u20D6', AccentWidth::cover}},
};

// \bm and \boldsymbol: unicode-math's bold italic for letters (bold upright
// for what is upright, digits and capital Greek); \boldsymbol keeps the bold
// upright it has always had here.
constexpr std::pair<std::string_view, AlphabetCommand> kAlphabetCommands[] = {
    {"mathrm", {Alphabet::upright, false}}, {"mathup", {Alphabet::upright, false}},
    {"text", {Alphabet::upright, false, true}}, {"textrm", {Alphabet::upright, false, true}},
    {"operatorname", {Alphabet::upright, true}},
    {"mathbf", {Alphabet::bold, false}},    {"boldsymbol", {Alphabet::bold, false}},
    {"textbf", {Alphabet::bold, false}},    {"bm", {Alphabet::bold_italic, false}},
    {"mathsf", {Alphabet::sans, false}},    {"textsf", {Alphabet::sans, false}},
    {"mathfrak", {Alphabet::fraktur, false}},
    {"mathbb", {Alphabet::blackboard, false}}, {"mathcal", {Alphabet::calligraphic, false}},
    {"mathit", {Alphabet::italic, false}},
};

constexpr std::string_view kOperatorNames[] = {"sin",    "cos",    "tan",    "exp",   "log",  "ln",  "det",  "tr",
                                               "trace",  "rank",   "arccos", "arcsin", "arctan", "atan2", "sgn", "min",
                                               "max",    "dim",    "ker",    "span",  "diag", "Adj"};

constexpr std::pair<std::string_view, double> kSpaces[] = {{",", 3.0 / 18}, {":", 4.0 / 18}, {">", 4.0 / 18},
                                                           {";", 5.0 / 18}, {"!", -3.0 / 18}, {" ", 1.0 / 3},
                                                           {"quad", 1.0}, {"qquad", 2.0}};

template <class Table>
auto lookup(const Table& table, std::string_view name) -> std::optional<decltype(std::begin(table)->second)> {
  for (const auto& [n, v] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Symbol> command_symbol(std::string_view name) {
  auto it = table().find(name);
  if (it == table().end()) return std::nullopt;
  return it->second;
}

std::optional<Symbol> math_character(char32_t c) {
  if (c >= U'0' && c <= U'9') return Symbol{c, C::ord};
  switch (c) {
    case U'+': return Symbol{U'+', C::bin};
    case U'-': return Symbol{U'−', C::bin};  // a minus sign, not a hyphen
    case U'*': return Symbol{U'∗', C::bin};
    case U'/': return Symbol{U'/', C::ord};
    case U'=': return Symbol{U'=', C::rel};
    case U'<': return Symbol{U'<', C::rel};
    case U'>': return Symbol{U'>', C::rel};
    case U':': return Symbol{U':', C::rel};
    case U',': return Symbol{U',', C::punct};
    case U';': return Symbol{U';', C::punct};
    case U'.': return Symbol{U'.', C::ord};
    case U'!': return Symbol{U'!', C::close};
    case U'?': return Symbol{U'?', C::close};
    case U'(': return Symbol{U'(', C::open};
    case U'[': return Symbol{U'[', C::open};
    case U')': return Symbol{U')', C::close};
    case U']': return Symbol{U']', C::close};
    case U'|': return Symbol{U'|', C::ord};
    case U'@': return Symbol{U'@', C::ord};
    default: return std::nullopt;
  }
}

namespace {

// Where a Greek variant letter (ϵ ϑ ϕ ϱ ϖ) stands after alpha in the math
// italic and bold italic blocks, which lay them out alike; 0 for others.
int greek_variant(char32_t c) {
  switch (c) {
    case U'ϵ': return 26;
    case U'ϑ': return 27;
    case U'ϕ': return 29;
    case U'ϱ': return 30;
    case U'ϖ': return 31;
    default: return 0;
  }
}

// Letters Unicode had before the mathematical alphanumerics (ℝ, ℜ, ℱ …):
// their places in the math blocks are left empty.
struct Letterlike {
  Alphabet alphabet;
  char32_t letter, codepoint;
};
constexpr Letterlike kLetterlikes[] = {
    {Alphabet::fraktur, U'C', U'ℭ'},      {Alphabet::fraktur, U'H', U'ℌ'},      {Alphabet::fraktur, U'I', U'ℑ'},
    {Alphabet::fraktur, U'R', U'ℜ'},      {Alphabet::fraktur, U'Z', U'ℨ'},      {Alphabet::blackboard, U'C', U'ℂ'},
    {Alphabet::blackboard, U'H', U'ℍ'},   {Alphabet::blackboard, U'N', U'ℕ'},   {Alphabet::blackboard, U'P', U'ℙ'},
    {Alphabet::blackboard, U'Q', U'ℚ'},   {Alphabet::blackboard, U'R', U'ℝ'},   {Alphabet::blackboard, U'Z', U'ℤ'},
    {Alphabet::calligraphic, U'B', U'ℬ'}, {Alphabet::calligraphic, U'E', U'ℰ'}, {Alphabet::calligraphic, U'F', U'ℱ'},
    {Alphabet::calligraphic, U'H', U'ℋ'}, {Alphabet::calligraphic, U'I', U'ℐ'}, {Alphabet::calligraphic, U'L', U'ℒ'},
    {Alphabet::calligraphic, U'M', U'ℳ'}, {Alphabet::calligraphic, U'R', U'ℛ'},
};

}  // namespace

char32_t styled_letter(char32_t c, Alphabet a) {
  for (const Letterlike& l : kLetterlikes) {
    if (l.alphabet == a && l.letter == c) return l.codepoint;
  }
  const bool lower = c >= U'a' && c <= U'z', upper = c >= U'A' && c <= U'Z';
  const bool greek_lower = c >= U'α' && c <= U'ω';
  const bool greek_upper = c >= U'Α' && c <= U'Ω';
  const bool digit = c >= U'0' && c <= U'9';
  switch (a) {
    case Alphabet::upright: return c;
    case Alphabet::italic:
      if (c == U'h') return U'ℎ';
      if (lower) return U'𝑎' + (c - U'a');
      if (upper) return U'𝐴' + (c - U'A');
      if (greek_lower) return U'𝛼' + (c - U'α');
      if (const int k = greek_variant(c)) return U'𝛼' + k;
      return c;
    case Alphabet::bold:
      if (lower) return U'𝐚' + (c - U'a');
      if (upper) return U'𝐀' + (c - U'A');
      if (digit) return U'𝟎' + (c - U'0');
      if (greek_lower) return U'𝛂' + (c - U'α');
      if (greek_upper) return U'𝚨' + (c - U'Α');
      return c;
    case Alphabet::bold_italic:
      if (lower) return U'𝒂' + (c - U'a');
      if (upper) return U'𝑨' + (c - U'A');
      if (greek_lower) return U'𝜶' + (c - U'α');
      if (const int k = greek_variant(c)) return U'𝜶' + k;
      return styled_letter(c, Alphabet::bold);  // digits and capital Greek: bold upright, as \bm sets them
    case Alphabet::sans:
      if (lower) return U'𝖺' + (c - U'a');
      if (upper) return U'𝖠' + (c - U'A');
      if (digit) return U'𝟢' + (c - U'0');
      return c;
    case Alphabet::fraktur:
      if (upper) return U'𝔄' + (c - U'A');
      if (lower) return U'𝔞' + (c - U'a');
      return c;
    case Alphabet::blackboard:
      if (upper) return U'𝔸' + (c - U'A');
      if (lower) return U'𝕒' + (c - U'a');
      if (digit) return U'𝟘' + (c - U'0');
      return c;
    case Alphabet::calligraphic:
      if (upper) return U'𝒜' + (c - U'A');
      return c;
  }
  return c;
}

char32_t latin_of_math_italic(char32_t c) {
  if (c == U'ℎ') return U'h';
  if (c >= U'𝐴' && c <= U'𝑍') return U'A' + (c - U'𝐴');
  if (c >= U'𝑎' && c <= U'𝑧') return U'a' + (c - U'𝑎');
  return 0;
}

bool is_calligraphic(char32_t c) {
  for (const Letterlike& l : kLetterlikes) {
    if (l.alphabet == Alphabet::calligraphic && l.codepoint == c) return true;
  }
  return c >= U'𝒜' && c <= U'𝒵';
}

std::optional<Accent> accent(std::string_view name) { return lookup(kAccents, name); }

std::optional<AlphabetCommand> alphabet_command(std::string_view name) { return lookup(kAlphabetCommands, name); }

bool is_operator_name(std::string_view n) {
  for (std::string_view o : kOperatorNames) {
    if (n == o) return true;
  }
  return false;
}

std::optional<double> space_em(std::string_view n) { return lookup(kSpaces, n); }

std::optional<char32_t> delimiter(std::string_view t) {
  if (t == "(" || t == ")" || t == "[" || t == "]" || t == "|" || t == "/") return char32_t(t[0]);
  if (t == ".") return char32_t(0);
  if (t == "\\{" || t == "\\lbrace") return U'{';
  if (t == "\\}" || t == "\\rbrace") return U'}';
  if (t == "\\|" || t == "\\Vert" || t == "\\lVert" || t == "\\rVert") return U'‖';
  if (t == "\\vert" || t == "\\lvert" || t == "\\rvert") return U'|';
  if (t == "\\langle") return U'⟨';
  if (t == "\\rangle") return U'⟩';
  return std::nullopt;
}

std::vector<std::string_view> known_symbol_commands() {
  std::vector<std::string_view> out;
  for (const auto& [n, sym] : table()) out.push_back(n);
  for (const auto& [n, a] : kAccents) out.push_back(n);
  for (const auto& [n, a] : kAlphabetCommands) out.push_back(n);
  for (std::string_view n : kOperatorNames) out.push_back(n);
  for (const auto& [n, em] : kSpaces) out.push_back(n);
  return out;
}

}  // namespace geofig::typeset
