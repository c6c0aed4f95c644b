// Numbers in labels: `{= EXPR}` or `{= EXPR : FORMAT}` in a label's TeX is
// replaced by the value of EXPR, so coordinates, angles and determinants
// shown in a figure are the core's, never typed: 'x_1 = {= c.x : .2f}',
// '\theta = {= angle(R) / deg : .0f}^\circ', 'P_{= k}' in a loop.
// A number is written with FORMAT (`.Nf` fixed, `.Ng` significant digits,
// `.Ne` exponent, `d` whole), by default with at most three decimals and no
// trailing zeros; an exponent is set as `\times 10^{n}`; a vector is
// `(x, y, z)`, a quaternion `(q1, q2, q3, q4)` and a matrix a bracketed matrix, each entry so formatted.
#pragma once

#include <string>

#include "scene/expression.h"

namespace geofig::scene {

// `text` with every `{= … }` replaced. `at` is where the text's first
// character stands in the file, for errors at the column of the expression.
// Throws SceneError.
std::string with_numbers(const std::string& text, const Environment& env, const Position& at);

// One number written with FORMAT as `{= v : FORMAT}` writes it (empty: the
// default), for the values a measuring item shows; a bad format is an error at `at`.
std::string formatted_number(double v, const std::string& format, const Position& at);

}  // namespace geofig::scene
