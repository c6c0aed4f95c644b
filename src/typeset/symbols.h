// The characters and commands of the label language: what each maps to in
// Unicode (and so in Latin Modern Math), and with which atom class.
#pragma once

#include <optional>
#include <string_view>

#include "typeset/ast.h"

namespace geofig::typeset {

enum class Alphabet { italic, upright, bold, blackboard, calligraphic };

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

// A letter of the calligraphic (script) alphabet styled_letter gives.
bool is_calligraphic(char32_t c);

// Accent commands: \vec, \hat, \bar, \tilde, \dot, \ddot, \check.
std::optional<char32_t> accent_codepoint(std::string_view name);

// Upright operator names: \sin, \cos, \exp, \log, \det, \tr …
bool is_operator_name(std::string_view name);

// Spacing commands in em: \, \: \; \! \quad \qquad and "\ ".
std::optional<double> space_em(std::string_view name);

// Delimiter after \left or \right: ( ) [ ] | . \{ \} \| \langle \rangle.
std::optional<char32_t> delimiter(std::string_view token);

}  // namespace geofig::typeset
