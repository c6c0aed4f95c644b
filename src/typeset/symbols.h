// The characters and commands of the label language: what each maps to in
// Unicode (and so in Latin Modern Math), and with which atom class.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "typeset/ast.h"

namespace geofig::typeset {

enum class Alphabet { italic, upright, bold, bold_italic, sans, fraktur, blackboard, calligraphic };

struct Symbol {
  char32_t codepoint;
  AtomClass klass;
};

// A command naming one symbol (\alpha, \oplus, \to, \{ …); nullopt if none.
std::optional<Symbol> command_symbol(std::string_view name);

// A plain character in math mode (+, =, (, digits…); nullopt for letters.
std::optional<Symbol> math_character(char32_t c);

// A Latin letter or Greek code point in the given alphabet.
char32_t styled_letter(char32_t c, Alphabet a);

// The plain Latin letter (a–z, A–Z) a math-italic letter is (𝑎 → a, ℎ → h);
// 0 for any other character. A face with no math-italic block (the sans
// choice's letters) sets the plain letter.
char32_t latin_of_math_italic(char32_t c);

// A letter of the calligraphic (script) alphabet styled_letter gives.
bool is_calligraphic(char32_t c);

struct Accent {
  char32_t codepoint;
  AccentWidth width;
};

// Accent commands: \vec, \hat, \bar, \tilde, \dot, \ddot, \check, \acute,
// \grave, \breve; the wide \widehat, \widetilde; the stretching
// \overrightarrow, \overleftarrow.
std::optional<Accent> accent(std::string_view name);

// Commands that set their argument in an alphabet: \mathrm, \text, \mathbf,
// \bm, \mathsf, \mathfrak … (\operatorname also makes it an operator).
struct AlphabetCommand {
  Alphabet alphabet;
  bool operator_name;
  // \text and \textrm: words, set in the text face (the family's roman
  // beside its math font), as amsmath's \text sets them in the document's.
  bool text_face = false;
};
std::optional<AlphabetCommand> alphabet_command(std::string_view name);

// Upright operator names: \sin, \cos, \exp, \log, \det, \tr …
bool is_operator_name(std::string_view name);

// Spacing commands in em: \, \: \; \! \quad \qquad and "\ ".
std::optional<double> space_em(std::string_view name);

// Delimiter after \left or \right: ( ) [ ] | . \{ \} \| \langle \rangle \lVert …
std::optional<char32_t> delimiter(std::string_view token);

// Every command name the functions above know (for a did-you-mean).
std::vector<std::string_view> known_symbol_commands();

}  // namespace geofig::typeset
