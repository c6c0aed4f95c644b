#include "scene/objects.h"

#include <algorithm>
#include <cctype>

#include "scene/object_kind.h"

namespace geofig::scene {

const std::vector<ObjectKind>& object_kind_table() {
  static const std::vector<ObjectKind> table = [] {
    std::vector<ObjectKind> all;
    for (auto family : {space_object_kinds, motion_object_kinds}) {
      for (ObjectKind& k : family()) all.push_back(std::move(k));
    }
    return all;
  }();
  return table;
}

const std::vector<std::string>& object_kinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ObjectKind& k : object_kind_table()) n.emplace_back(k.name);
    return n;
  }();
  return names;
}

const Record& object_of(const Reader& r, const YAML::Node& n, const char* kind) {
  const Record& rec = r.object(n);
  if (rec.kind != kind && !(std::string(kind) == "basis" && rec.kind == "dual basis")) {
    r.fail(n, "'" + r.word(n) + "' is " + rec.kind + ", not " + kind);
  }
  return rec;
}

geometry::MatX basis_matrix(const Record& b) {
  const int n = b.field("b3") ? 3 : 2;
  geometry::MatX m(3, n);
  for (int i = 0; i < n; ++i) m.col(i) = vector_field(b, "b" + std::to_string(i + 1));
  return m;
}

int dimension_of(const Record& b) { return int(std::get<double>(*b.field("dimension"))); }

namespace {

// "unknown object": the closest of the kinds and of their spellings; a
// spelling answers with how what it means is written (`quaternion`, or a
// misspelt `quaternoin`, is written as a rotation), a kind with its name.
[[noreturn]] void fail_unknown_kind(const Reader& r, const YAML::Node& key) {
  const std::string kind = key.Scalar();
  std::vector<std::string> words = object_kinds();
  std::vector<const char*> hints(words.size(), nullptr);
  for (const ObjectKind& k : object_kind_table()) {
    for (const ObjectSpelling& s : k.spellings) {
      if (kind == s.written) r.fail(key, "unknown object '" + kind + "'; " + s.hint);
      words.emplace_back(s.written);
      hints.push_back(s.hint);
    }
  }
  const std::string guess = closest(kind, words);
  const size_t at = size_t(std::find(words.begin(), words.end(), guess) - words.begin());
  if (!guess.empty() && hints[at]) r.fail(key, "unknown object '" + kind + "'; " + hints[at]);
  r.fail(key, "unknown object '" + kind + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
}

}  // namespace

void define_function(Reader& r, const YAML::Node& key, const YAML::Node& body) {
  const std::string signature = key.Scalar();
  const auto is_name = [](const std::string& w) {
    if (w.empty() || !(std::isalpha(static_cast<unsigned char>(w[0])) || w[0] == '_')) return false;
    return std::all_of(w.begin(), w.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
  };
  const size_t open = signature.find('(');
  const std::string name = signature.substr(0, open);
  if (!is_name(name) || signature.back() != ')') {
    r.fail(key, "a function is written f(t): EXPR, its name and its parameters' names in parentheses");
  }
  const std::vector<std::string>& builtin = builtin_functions();
  if (std::find(builtin.begin(), builtin.end(), name) != builtin.end()) {
    r.fail(key, "'" + name + "' is a function of the language; name yours otherwise");
  }
  Environment& env = r.env();
  if (env.functions.count(name) || env.objects.count(name) || env.params.count(name)) {
    r.fail(key, "'" + name + "' is defined twice");
  }
  UserFunction fn;
  std::string list = signature.substr(open + 1, signature.size() - open - 2);
  for (size_t start = 0; !list.empty() && start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    std::string param = list.substr(start, comma - start);
    param.erase(0, std::min(param.find_first_not_of(' '), param.size()));
    param.erase(param.find_last_not_of(' ') + 1);
    if (!is_name(param)) r.fail(key, "a function's parameters are names, f(t) or f(a, b); '" + param + "' is not one");
    if (std::find(fn.params.begin(), fn.params.end(), param) != fn.params.end()) {
      r.fail(key, "the parameter '" + param + "' is named twice");
    }
    fn.params.push_back(param);
    start = comma + 1;
  }
  if (!body.IsScalar()) r.fail(body, "a function's body is one expression, e.g. f(t): 'cos(t) * ex + sin(t) * ey'");
  fn.body = body.Scalar();
  fn.at = r.at(body);
  if (body.Tag() == "!") fn.at.column += 1;  // a quoted body starts after its quote
  env.functions[name] = std::move(fn);
}

Record object_record(Reader& r, const std::string& kind, const YAML::Node& args) {
  // An object written inline in an item: defined under a name no scene can
  // write (it has spaces), read back, and forgotten.
  const Position p = r.at(args);
  const std::string name = "inline " + kind + " at " + std::to_string(p.line) + ":" + std::to_string(p.column);
  YAML::Node spec(YAML::NodeType::Map);
  spec[kind] = args;
  define_object(r, name, spec);
  Record rec = r.env().objects.at(name);
  r.env().objects.erase(name);
  return rec;
}

void define_object(Reader& r, const std::string& name, const YAML::Node& spec) {
  Environment& env = r.env();
  if (env.objects.count(name) || env.params.count(name)) r.fail(spec, "'" + name + "' is defined twice");
  if (!spec.IsMap()) {
    const Value v = r.value(spec);
    if (auto* d = std::get_if<double>(&v)) {
      env.params[name] = *d;
      return;
    }
    if (std::holds_alternative<Motion>(v) || std::holds_alternative<PlaneMotion>(v)) {  // `L: 'n * m'`: a motion like {motion: ...}
      YAML::Node as_motion(YAML::NodeType::Map);
      as_motion["motion"] = spec;
      define_object(r, name, as_motion);
      return;
    }
    Record rec;
    rec.kind = std::holds_alternative<Vec3>(v) || std::holds_alternative<Vec2>(v) ? "vector"
               : std::holds_alternative<Quaternion>(v)                            ? "quaternion"
                                                                                  : "matrix";
    rec.main = "value";
    rec.set("value", v);
    env.objects[name] = rec;
    return;
  }
  if (spec.size() != 1) {
    std::string cut;
    for (const auto& kv : spec) cut = cut.empty() ? cut_at_comma_hint(kv.first) : cut;
    r.fail(spec, "an object is one kind with its arguments, e.g. {basis: [...]}" + cut);
  }
  const YAML::Node key = spec.begin()->first;
  const std::string kind = key.Scalar();
  const ObjectKind* k = nullptr;
  for (const ObjectKind& candidate : object_kind_table()) {
    if (kind == candidate.name) k = &candidate;
  }
  if (!k) fail_unknown_kind(r, key);
  Definition d = k->build(r, spec.begin()->second);
  if (auto* number = std::get_if<double>(&d)) env.params[name] = *number;
  else env.objects[name] = std::move(std::get<Record>(d));
}

}  // namespace geofig::scene
