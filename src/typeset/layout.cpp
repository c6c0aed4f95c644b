#include "typeset/layout.h"

#include <algorithm>
#include <cmath>

#include "typeset/glyph_assembly.h"
#include "typeset/glyph_profile.h"
#include "typeset/symbols.h"

namespace geofig::typeset {

void Box::append(const Box& b, double dx, double dy) {
  for (PlacedGlyph g : b.glyphs) {
    g.x += dx;
    g.y += dy;
    glyphs.push_back(g);
  }
  for (Rule r : b.rules) {
    r.x += dx;
    r.y += dy;
    rules.push_back(r);
  }
  height = std::max(height, b.height + dy);
  depth = std::max(depth, b.depth - dy);
}

namespace {

// TeX's inter-atom spacing (The TeXbook, ch. 18): 1 thin, 2 medium, 3 thick;
// negative: only in text style, not in scripts.
constexpr int kSpacing[8][8] = {
    //  ord  op  bin  rel open close punct inner
    {0, 1, -2, -3, 0, 0, 0, -1},     // ord
    {1, 1, 0, -3, 0, 0, 0, -1},      // op
    {-2, -2, 0, 0, -2, 0, 0, -2},    // bin
    {-3, -3, 0, 0, -3, 0, 0, -3},    // rel
    {0, 0, 0, 0, 0, 0, 0, 0},        // open
    {0, 1, -2, -3, 0, 0, 0, -1},     // close
    {-1, -1, 0, -1, -1, -1, -1, -1}, // punct
    {-1, 1, -2, -3, -1, 0, -1, -1},  // inner
};
constexpr double kMu[4] = {0, 3.0 / 18, 4.0 / 18, 5.0 / 18};  // em

// The style of scripts (TeX's rules 17, 18): display and text give script.
Style script_style(Style s) { return s <= Style::text ? Style::script : Style::script_script; }
// The style of a fraction's parts (rule 15): one step smaller.
Style fraction_style(Style s) { return s == Style::display ? Style::text : script_style(s); }
// 0 at text size, 1 and 2 in scripts: which 'ssty' variant a glyph takes.
int script_level(Style s) { return s <= Style::text ? 0 : (s == Style::script ? 1 : 2); }

}  // namespace

double Layout::em(Style s) const {
  const MathConstants& k = fonts_.math->math()->constants();
  switch (s) {
    case Style::display:
    case Style::text: return size_px_;
    case Style::script: return size_px_ * k.script_percent_scale_down / 100.0;
    case Style::script_script: return size_px_ * k.script_script_percent_scale_down / 100.0;
  }
  return size_px_;
}

double Layout::font_units(int v, Style s) const { return v * em(s) / fonts_.math->units_per_em(); }

Box Layout::glyph_box(const Font& f, uint32_t g, Style s, bool math_font) const {
  const GlyphMetrics& m = f.metrics(g);
  const double k = em(s) / f.units_per_em();
  Box b;
  b.width = m.advance * k;
  b.height = std::max(0.0, m.y_max * k);
  b.depth = std::max(0.0, -m.y_min * k);
  if (math_font) {
    b.italic = f.math()->italic_correction(g) * k;
    if (auto a = f.math()->top_accent_attachment(g)) b.accent_x = *a * k;
  }
  b.glyphs.push_back(PlacedGlyph{&f, g, em(s), 0, 0});
  return b;
}

Layout::Face Layout::face_of(const Node& n) const {
  if (n.font == FontChoice::text) return {fonts_.text.get(), n.codepoint, false};
  if (fonts_.letters) {
    // The sans choice, as beamer sets slide math: variables in the sans
    // oblique, digits and upright letters (\mathrm, \cos) in the sans upright.
    if (const char32_t latin = latin_of_math_italic(n.codepoint)) return {fonts_.letters.get(), latin, false};
    const char32_t c = n.codepoint;
    if ((c >= U'0' && c <= U'9') || (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z')) return {fonts_.text.get(), c, false};
  }
  return {fonts_.math.get(), n.codepoint, true};
}

Box Layout::symbol(const Node& n, Style s) const {
  const Face face = face_of(n);
  const Font& f = *face.font;
  const auto g = f.glyph(face.codepoint);
  if (!g) return Box{};
  if (!face.math) {
    Box b = glyph_box(f, *g, s, false);
    // A text face has no italic corrections: an oblique letter's overhang
    // past its advance stands in for one, so a superscript clears its ink.
    if (face.font == fonts_.letters.get()) {
      const GlyphMetrics& m = f.metrics(*g);
      b.italic = std::max(0, m.x_max - m.advance) * em(s) / f.units_per_em();
    }
    return b;
  }
  // In scripts, the math font's script-size variants ('ssty'), as LuaTeX and
  // XeTeX use them: drawn for 70 % and 50 %, not the text glyph scaled down.
  return glyph_box(f, f.script_variant(*g, script_level(s)), s, true);
}

Box Layout::node(const Node& n, Style s, bool cramped, AtomClass& klass) {
  klass = AtomClass::ord;
  switch (n.kind) {
    case Node::Kind::symbol: {
      klass = n.klass;
      Box b = symbol(n, s);
      b.width += b.italic;  // TeX adds a character's italic correction when no script follows
      return b;
    }
    case Node::Kind::group: {
      Box b = list(n.kids, s, cramped);
      if (n.klass == AtomClass::op) klass = AtomClass::op;
      return b;
    }
    case Node::Kind::text: {
      Box b;
      for (const Node& c : n.kids) {
        if (c.codepoint == U' ') {
          if (auto g = fonts_.text->glyph(U' ')) b.width += fonts_.text->metrics(*g).advance * em(s) / fonts_.text->units_per_em();
          continue;
        }
        Box g = symbol(c, s);
        b.append(g, b.width, 0);
        b.width += g.width;
      }
      return b;
    }
    case Node::Kind::scripts: {
      AtomClass base_class = AtomClass::ord;
      if (n.kids[0].kind == Node::Kind::symbol) base_class = n.kids[0].klass;
      klass = base_class == AtomClass::op ? AtomClass::op : base_class;
      return scripts(n, s, cramped);
    }
    case Node::Kind::accent: return accent(n, s, cramped);
    case Node::Kind::overline: return overline(n, s);
    case Node::Kind::styled:
      return node(n.kids[0], n.forced_style == ForcedStyle::display ? Style::display : Style::text, cramped, klass);
    case Node::Kind::fraction: klass = AtomClass::inner; return fraction(n, s, cramped);
    case Node::Kind::radical: return radical(n, s, cramped);
    case Node::Kind::delimited: klass = AtomClass::inner; return delimited(n, s, cramped);
    case Node::Kind::matrix: klass = AtomClass::inner; return matrix(n, s, cramped);
    case Node::Kind::space: {
      Box b;
      b.width = n.em * em(s);
      return b;
    }
  }
  return Box{};
}

Box Layout::list(const std::vector<Node>& kids, Style s, bool cramped, AtomClass* first, AtomClass* last) {
  struct Item {
    Box box;
    AtomClass klass;
    bool atom;
  };
  std::vector<Item> items;
  for (const Node& k : kids) {
    AtomClass c = AtomClass::ord;
    Box b = node(k, s, cramped, c);
    items.push_back({std::move(b), c, k.kind != Node::Kind::space});
  }
  // A binary operator with nothing to operate on becomes ordinary (rules 5, 6).
  int prev = -1;
  for (size_t i = 0; i < items.size(); ++i) {
    if (!items[i].atom) continue;
    AtomClass& c = items[i].klass;
    const AtomClass p = prev < 0 ? AtomClass::open : items[size_t(prev)].klass;
    if (c == AtomClass::bin && (prev < 0 || p == AtomClass::bin || p == AtomClass::op || p == AtomClass::rel ||
                                p == AtomClass::open || p == AtomClass::punct)) {
      c = AtomClass::ord;
    }
    if ((c == AtomClass::rel || c == AtomClass::close || c == AtomClass::punct) && prev >= 0 &&
        items[size_t(prev)].klass == AtomClass::bin) {
      items[size_t(prev)].klass = AtomClass::ord;
    }
    prev = int(i);
  }
  if (prev >= 0 && items[size_t(prev)].klass == AtomClass::bin) items[size_t(prev)].klass = AtomClass::ord;

  Box out;
  int last_atom = -1;
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].atom && last_atom >= 0) {
      const int code = kSpacing[int(items[size_t(last_atom)].klass)][int(items[i].klass)];
      if (code > 0 || (code < 0 && s <= Style::text)) out.width += kMu[std::abs(code)] * em(s);
    }
    out.append(items[i].box, out.width, 0);
    out.width += items[i].box.width;
    if (items[i].atom) {
      if (last_atom < 0 && first) *first = items[i].klass;
      last_atom = int(i);
    }
  }
  if (last && last_atom >= 0) *last = items[size_t(last_atom)].klass;
  // A box of one glyph keeps its italic correction and accent point, so an
  // accent or a superscript outside the braces still finds them.
  if (items.size() == 1) {
    out.italic = items[0].box.italic;
    out.accent_x = items[0].box.accent_x;
  }
  return out;
}

namespace {

// The one character a nucleus is, through braces (\mathcal{F}, \mathbf{R}
// and {F} are groups of one symbol here), or null. Such a nucleus takes its
// scripts as the character does: the subscript at its advance, the
// superscript after its italic correction, as unicode-math sets \mathcal{F}
// and \mathbf{R}, which are one math character there. (Plain TeX would also
// put the subscript of a literal {F} after the italic correction.)
const Node* sole_symbol(const Node& n) {
  if (n.kind == Node::Kind::symbol) return &n;
  if (n.kind == Node::Kind::group && n.kids.size() == 1 && n.klass == AtomClass::ord) return sole_symbol(n.kids[0]);
  return nullptr;
}

}  // namespace

Box Layout::scripts(const Node& n, Style s, bool cramped) {
  const MathConstants& k = fonts_.math->math()->constants();
  if (n.kids[0].kind == Node::Kind::accent) {
    if (const Node* letter = sole_symbol(n.kids[0].kids[0])) {
      // An accented single character with scripts (The TeXbook, Appendix G,
      // rule 12): the scripts go on the character, at its heights, and the
      // accent stays where it is over the character alone — \vec{b}^*_1 has
      // its star beside the b at a superscript's height, not above the arrow.
      Node on_letter = n;
      on_letter.kids[0] = *letter;
      Box out = scripts(on_letter, s, cramped);
      out.append(accent_mark(n.kids[0], symbol(*letter, s), s), 0, 0);
      return out;
    }
  }
  const Node* sole = sole_symbol(n.kids[0]);
  const Node& base_node = sole ? *sole : n.kids[0];
  const bool char_base = sole != nullptr;
  AtomClass ignored;
  Box base = char_base ? symbol(base_node, s) : node(base_node, s, cramped, ignored);
  const Style ss = script_style(s);
  size_t next = 1;
  Box sub, sup, primes;
  bool has_sup = false;
  if (n.has_sub) sub = node(n.kids[next++], ss, true, ignored);
  if (n.has_sup) {
    // Leading primes at text size are set at the base's size on its baseline:
    // OpenType math fonts (Latin Modern Math, TeX Gyre's) draw U+2032 already
    // small and raised, as TeX's ^\prime looks. One, two or three primes are one glyph (′ ″ ‴), kerned by the font.
    // In a script (x_{\beta'}) a prime is what TeX makes it, ^\prime: the
    // script-size prime ('ssty'), which Latin Modern Math draws unraised, set
    // as a superscript; only at text size is the raised glyph itself used.
    const auto& kids = n.kids[next].kids;
    size_t count = 0;
    while (s <= Style::text && count < kids.size() && kids[count].kind == Node::Kind::symbol && kids[count].codepoint == U'′') {
      ++count;
    }
    for (size_t done = 0; done < count;) {
      const size_t k3 = std::min<size_t>(3, count - done);
      Node p = kids[done];
      p.codepoint = k3 == 1 ? U'′' : k3 == 2 ? U'″' : U'‴';
      Box g = symbol(p, s);
      primes.append(g, primes.width, 0);
      primes.width += g.width;
      done += k3;
    }
    const std::vector<Node> rest(kids.begin() + long(count), kids.end());
    has_sup = !rest.empty();
    if (has_sup) sup = list(rest, ss, cramped);
  }
  const auto fu = [&](int v) { return font_units(v, s); };
  double u = 0, v = 0;
  if (has_sup) {
    u = std::max({fu(cramped ? k.superscript_shift_up_cramped : k.superscript_shift_up),
                  fu(k.superscript_bottom_min) + sup.depth,
                  char_base ? 0.0 : base.height - fu(k.superscript_baseline_drop_max)});
  }
  if (n.has_sub) {
    v = std::max({fu(k.subscript_shift_down), sub.height - fu(k.subscript_top_max),
                  char_base ? 0.0 : base.depth + fu(k.subscript_baseline_drop_min)});
  }
  if (n.has_sub && has_sup) {
    const double gap = (u - sup.depth) - (sub.height - v);
    if (gap < fu(k.sub_superscript_gap_min)) v += fu(k.sub_superscript_gap_min) - gap;
    const double lift = fu(k.superscript_bottom_max_with_subscript) - (u - sup.depth);
    if (lift > 0) {
      u += lift;
      v -= lift;
    }
  }
  Box out;
  out.append(base, 0, 0);
  out.append(primes, base.width + base.italic, 0);
  const double x_sup = base.width + base.italic + primes.width;
  double x_sub = base.width;
  if (n.has_sub && char_base && is_calligraphic(base_node.codepoint) && !base.glyphs.empty()) {
    // A calligraphic letter's advance holds its overhang (it has no italic
    // correction to take off), so the subscript goes where the letter's ink
    // ends at the subscript's own heights, a script space after it.
    const PlacedGlyph& g = base.glyphs.front();
    const double unit = em(s) / g.font->units_per_em();
    if (const auto r = ink_right_in_band(*g.font, g.glyph, (-v - sub.depth) / unit, (-v + sub.height) / unit)) {
      x_sub = std::min(x_sub, *r * unit + fu(k.space_after_script));
    }
  }
  double right = base.width + (has_sup || n.has_sub ? 0 : base.italic) + primes.width;
  if (has_sup) {
    out.append(sup, x_sup, u);
    right = std::max(right, x_sup + sup.width);
  }
  if (n.has_sub) {
    out.append(sub, x_sub, -v);
    right = std::max(right, x_sub + sub.width);
  }
  out.width = right + fu(k.space_after_script);
  return out;
}

Box Layout::accent(const Node& n, Style s, bool cramped) {
  (void)cramped;
  const Node& body_node = n.kids[0];
  AtomClass ignored;
  const Box body = body_node.kind == Node::Kind::symbol ? symbol(body_node, s) : node(body_node, s, true, ignored);
  Box out;
  out.append(body, 0, 0);
  out.append(accent_mark(n, body, s), 0, 0);
  out.width = body.width;
  out.italic = body.italic;
  out.accent_x = body.accent_x;
  return out;
}

// The accent of `n` placed over `body` (TeX's rule 12): centred on the
// body's top-accent attachment (a stretched accent on its middle), raised
// by what the body stands above the font's AccentBaseHeight, for which the
// accent is drawn. A box of no width, in the body's frame.
Box Layout::accent_mark(const Node& n, const Box& body, Style s) const {
  const auto g = fonts_.math->glyph(n.codepoint);
  if (!g) return Box{};
  const Box mark = wide_glyph(*g, n.accent_width, body.width, s);
  const double raise = std::max(0.0, body.height - font_units(fonts_.math->math()->constants().accent_base_height, s));
  const double base_x = body.accent_x >= 0 && n.accent_width != AccentWidth::cover ? body.accent_x : 0.5 * body.width;
  Box out;
  out.append(mark, base_x - mark.accent_x, raise);
  return out;
}

// A glyph as wide as `width` asks for `target`, with its accent point (its
// attachment, else the middle of its ink) always set.
Box Layout::wide_glyph(uint32_t glyph, AccentWidth width, double target, Style s) const {
  const Font& f = *fonts_.math;
  const double k = em(s) / f.units_per_em();
  uint32_t chosen = glyph;
  if (const GlyphConstruction* c = width == AccentWidth::fixed ? nullptr : f.math()->horizontal(glyph)) {
    bool wide_enough = false;
    for (const auto& [v, advance] : c->variants) {
      if (width == AccentWidth::widest_within && advance * k > target) break;
      chosen = v;
      if (width == AccentWidth::cover && advance * k >= target) {
        wide_enough = true;
        break;
      }
    }
    if (width == AccentWidth::cover && !wide_enough && !c->assembly.empty()) {
      const Assembly a = assemble(c->assembly, f.math()->min_connector_overlap(), target / k);
      Box out;
      const int id = ++assemblies_;
      for (const AssembledPart& p : a.parts) {
        Box part = glyph_box(f, p.glyph, s, true);
        part.glyphs.front().assembly = id;
        out.append(part, p.offset * k, 0);
      }
      out.width = a.length * k;
      out.accent_x = 0.5 * out.width;
      return out;
    }
  }
  Box b = glyph_box(f, chosen, s, true);
  if (b.accent_x < 0) {
    const GlyphMetrics& m = f.metrics(chosen);
    b.accent_x = 0.5 * (m.x_min + m.x_max) * k;
  }
  return b;
}

// \overline (TeX's rule 9): the body cramped, a rule of the font's overbar
// thickness a gap above it, and room above the rule.
Box Layout::overline(const Node& n, Style s) {
  const MathConstants& k = fonts_.math->math()->constants();
  const Node& body_node = n.kids[0];
  AtomClass ignored;
  const Box body = body_node.kind == Node::Kind::symbol ? symbol(body_node, s) : node(body_node, s, true, ignored);
  const double gap = font_units(k.overbar_vertical_gap, s), t = font_units(k.overbar_rule_thickness, s);
  Box out;
  out.append(body, 0, 0);
  out.rules.push_back(Rule{0, body.height + gap, body.width, t});
  out.width = body.width;
  out.height = body.height + gap + t + font_units(k.overbar_extra_ascender, s);
  return out;
}

Box Layout::fraction(const Node& n, Style s, bool cramped) {
  const MathConstants& k = fonts_.math->math()->constants();
  const Style ns = fraction_style(s);
  const bool display = s == Style::display;
  Box num = list({n.kids[0]}, ns, cramped), den = list({n.kids[1]}, ns, true);
  const auto fu = [&](int v) { return font_units(v, s); };
  const double axis = fu(k.axis_height), t = fu(k.fraction_rule_thickness);
  double up = fu(display ? k.fraction_numerator_display_style_shift_up : k.fraction_numerator_shift_up);
  double down = fu(display ? k.fraction_denominator_display_style_shift_down : k.fraction_denominator_shift_down);
  const double num_gap = fu(display ? k.fraction_num_display_style_gap_min : k.fraction_numerator_gap_min);
  const double den_gap = fu(display ? k.fraction_denom_display_style_gap_min : k.fraction_denominator_gap_min);
  if ((up - num.depth) - (axis + t / 2) < num_gap) up = axis + t / 2 + num_gap + num.depth;
  if ((axis - t / 2) - (den.height - down) < den_gap) down = den.height + den_gap - (axis - t / 2);
  const double pad = 0.12 * em(s), w = std::max(num.width, den.width);
  Box out;
  out.append(num, pad + (w - num.width) / 2, up);
  out.append(den, pad + (w - den.width) / 2, -down);
  out.rules.push_back(Rule{pad, axis - t / 2, w, t});
  out.height = std::max(out.height, axis + t / 2);
  out.width = w + 2 * pad;
  return out;
}

uint32_t Layout::vertical_variant(uint32_t glyph, double target, Style s) const {
  // The first of the MATH table's size variants that is tall enough, else the largest.
  const Font& f = *fonts_.math;
  uint32_t chosen = glyph;
  if (const auto* variants = f.math()->vertical_variants(glyph)) {
    const double k = em(s) / f.units_per_em();
    for (const auto& [g, advance] : *variants) {
      chosen = g;
      if (advance * k >= target) break;
    }
  }
  return chosen;
}

Box Layout::delimiter_glyph(char32_t cp, double target, Style s) const {
  const Font& f = *fonts_.math;
  auto g = f.glyph(cp);
  if (!g) return Box{};
  const uint32_t chosen = vertical_variant(*g, target, s);
  Box b = glyph_box(f, chosen, s, true);
  // Centre the delimiter on the math axis, as \left and \right do.
  const MathConstants& k = f.math()->constants();
  const GlyphMetrics& m = f.metrics(chosen);
  const double scale = em(s) / f.units_per_em();
  const double dy = font_units(k.axis_height, s) - 0.5 * (m.y_max + m.y_min) * scale;
  Box out;
  out.append(b, 0, dy);
  out.width = b.width;
  return out;
}

Box Layout::radical(const Node& n, Style s, bool cramped) {
  const MathConstants& k = fonts_.math->math()->constants();
  (void)cramped;
  Box body = list({n.kids[0]}, s, true);
  const auto fu = [&](int v) { return font_units(v, s); };
  const double gap = fu(s == Style::display ? k.radical_display_style_vertical_gap : k.radical_vertical_gap);
  const double t = fu(k.radical_rule_thickness);
  const double needed = body.height + body.depth + gap + t;
  const Font& f = *fonts_.math;
  auto g = f.glyph(U'√');
  Box out;
  if (!g) return body;
  const uint32_t chosen = vertical_variant(*g, needed, s);
  Box rad = glyph_box(f, chosen, s, true);
  const GlyphMetrics& m = f.metrics(chosen);
  const double top = body.height + gap + t;
  const double dy = top - m.y_max * em(s) / f.units_per_em();
  out.append(rad, 0, dy);
  out.append(body, rad.width, 0);
  out.rules.push_back(Rule{rad.width, top - t, body.width, t});
  out.height = std::max(out.height, top + fu(k.radical_extra_ascender));
  out.width = rad.width + body.width;
  if (n.kids.size() < 2) return out;
  // \sqrt[3]{…}: the degree in script-script style, its baseline raised to
  // a percentage of the radical's height and depth above its bottom, kerned
  // before and after by the font's constants — plain TeX's \root with
  // 5 mu, 60 % and −10 mu, which are Latin Modern Math's values: the
  // radical sign starts under the degree.
  const Box degree = list({n.kids[1]}, Style::script_script, false);
  const double before = fu(k.radical_kern_before_degree), after = fu(k.radical_kern_after_degree);
  const double raise = k.radical_degree_bottom_raise_percent / 100.0 * (out.height + out.depth) - out.depth;
  Box rooted;
  rooted.append(degree, before, raise);
  const double x = before + degree.width + after;
  rooted.append(out, x, 0);
  rooted.width = x + out.width;
  return rooted;
}

Box Layout::delimited(const Node& n, Style s, bool cramped) {
  const MathConstants& k = fonts_.math->math()->constants();
  Box body = list(n.kids[0].kids, s, cramped);
  const double axis = font_units(k.axis_height, s);
  const double size = 2 * std::max(body.height - axis, body.depth + axis);
  const double target = std::max(size * 0.901, size - 0.5 * em(s) * 5.0 / 18.0);
  Box out;
  if (n.codepoint) {
    Box l = delimiter_glyph(n.codepoint, target, s);
    out.append(l, 0, 0);
    out.width = l.width;
  }
  out.append(body, out.width, 0);
  out.width += body.width;
  if (n.right) {
    Box r = delimiter_glyph(n.right, target, s);
    out.append(r, out.width, 0);
    out.width += r.width;
  }
  return out;
}

// A matrix as amsmath sets one: cells centred in their columns, columns a
// quad apart (2 \arraycolsep), rows at least a baseline (1.2 em) apart with
// a jot of room, the block centred on the math axis.
Box Layout::matrix(const Node& n, Style s, bool cramped) {
  std::vector<std::vector<Box>> cells;
  size_t columns = 0;
  for (const Node& row : n.kids) {
    cells.emplace_back();
    for (const Node& cell : row.kids) cells.back().push_back(list(cell.kids, s, cramped));
    columns = std::max(columns, cells.back().size());
  }
  std::vector<double> width(columns, 0.0);
  for (const auto& row : cells) {
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].width);
  }
  const double gap = em(s), strut_h = 0.7 * em(s), strut_d = 0.3 * em(s), jot = 0.25 * em(s);
  std::vector<double> height, depth;
  for (const auto& row : cells) {
    double h = strut_h, d = strut_d;
    for (const Box& b : row) {
      h = std::max(h, b.height);
      d = std::max(d, b.depth);
    }
    height.push_back(h);
    depth.push_back(d);
  }
  double total = 0;
  for (size_t r = 0; r < cells.size(); ++r) total += height[r] + depth[r] + (r ? jot : 0);
  const double axis = font_units(fonts_.math->math()->constants().axis_height, s);
  const double pad = 0.2 * em(s);  // clear of the brackets around it
  Box out;
  double top = axis + total / 2;  // the block's top edge, y up from the baseline
  for (size_t r = 0; r < cells.size(); ++r) {
    const double baseline = top - height[r];
    double x = pad;
    for (size_t c = 0; c < columns; ++c) {
      if (c < cells[r].size()) out.append(cells[r][c], x + (width[c] - cells[r][c].width) / 2, baseline);
      x += width[c] + (c + 1 < columns ? gap : 0);
    }
    top = baseline - depth[r] - jot;
  }
  double w = 2 * pad;
  for (size_t c = 0; c < columns; ++c) w += width[c] + (c + 1 < columns ? gap : 0);
  out.width = w;
  out.height = std::max(out.height, axis + total / 2);
  out.depth = std::max(out.depth, total / 2 - axis);
  return out;
}

Box Layout::lay_out(const Node& root) { return list(root.kids, Style::text, false); }

char32_t Layout::missing_glyph(const Node& n, int* column) const {
  if (n.kind == Node::Kind::symbol || n.kind == Node::Kind::accent) {
    const Face face = n.kind == Node::Kind::accent ? Face{fonts_.math.get(), n.codepoint, true} : face_of(n);
    if (n.codepoint != U' ' && !face.font->glyph(face.codepoint)) {
      if (column) *column = n.column;
      return n.codepoint;
    }
  }
  for (const Node& k : n.kids) {
    if (char32_t c = missing_glyph(k, column)) return c;
  }
  return 0;
}

}  // namespace geofig::typeset
