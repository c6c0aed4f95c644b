#include "cli/camera_edit.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "scene/diagnostic.h"

namespace geofig::cli {

namespace {

constexpr double kDegree = 180 / std::numbers::pi;

// `v` with at most `decimals` decimals and no trailing zeros: 35, -52.5, 0.125.
std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string vector_text(const std::array<double, 3>& v) {
  return "[" + number(v[0], 3) + ", " + number(v[1], 3) + ", " + number(v[2], 3) + "]";
}

std::string as_written(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

scene::SceneError error_at(const std::string& path, const YAML::Mark& m, const std::string& message) {
  return scene::SceneError(scene::Position{path, m.line + 1, m.column + 1}, message);
}

// The index just past the flow collection that opens at `open` ('{' or '['),
// quotes and nesting respected.
size_t flow_end(const std::string& text, size_t open) {
  int depth = 0;
  for (size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\'') {  // '' is a quote inside
      for (++i; i < text.size(); ++i) {
        if (text[i] != '\'') continue;
        if (i + 1 < text.size() && text[i + 1] == '\'') ++i;
        else break;
      }
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
    } else if (c == '#' && i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (--depth == 0) return i + 1;
    }
  }
  return std::string::npos;
}

// The index just past the last line of the block mapping whose first key is at
// `start`, its keys at `column`: the lines after it that are indented deeper
// than its parent's key belong to it; blank and comment lines belong only
// where more of it follows (a comment after it is the next key's). The line
// break of its last line is not included, nor a `\r` before it.
size_t block_end(const std::string& text, size_t start, int column) {
  auto line_end = [&](size_t from) {
    const size_t nl = text.find('\n', from);
    return nl == std::string::npos ? text.size() : nl;
  };
  auto content_end = [&](size_t from) {
    size_t e = line_end(from);
    if (e > from && text[e - 1] == '\r') --e;
    return e;
  };
  size_t end = content_end(start);
  for (size_t line = line_end(start) + 1; line < text.size(); line = line_end(line) + 1) {
    size_t i = line;
    while (i < text.size() && text[i] == ' ') ++i;
    const bool blank = i >= text.size() || text[i] == '\n' || text[i] == '\r' || text[i] == '#';
    if (blank) continue;
    if (int(i - line) < column) break;
    end = content_end(line);
  }
  return end;
}

// Where the value of the key `camera` at `key` begins: past its colon,
// spaces, line breaks and comments.
size_t value_start(const std::string& text, const YAML::Node& key) {
  size_t i = key.Mark().pos;
  if (text[i] == '"' || text[i] == '\'') i = text.find(text[i], i + 1) + 1;
  else i += key.Scalar().size();
  for (bool colon = false; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == ':' && !colon) {
      colon = true;
    } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
      break;
    }
  }
  return i;
}

// The end of the alias `*name` at `at`.
size_t alias_end(const std::string& text, size_t at) {
  size_t i = at + 1;
  while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != ',' && text[i] != '}' &&
         text[i] != ']') {
    ++i;
  }
  return i;
}

}  // namespace

CameraView view_of(const scene::CameraSpec& c) {
  CameraView v;
  v.target = {c.target.x(), c.target.y(), c.target.z()};
  v.fov = c.fov_deg;
  v.height = c.height;
  v.fit = c.fit_margin_px.has_value();
  v.orthographic = c.projection == scene::ProjectionKind::orthographic;
  const scene::Vec3 d = c.eye - c.target;
  v.distance = d.norm();
  if (v.distance > 0) {
    v.elevation = std::asin(std::clamp(d.z() / v.distance, -1.0, 1.0)) * kDegree;
    v.azimuth = std::atan2(d.y(), d.x()) * kDegree;
  }
  return v;
}

std::vector<std::pair<std::string, std::string>> camera_entries(const CameraView& v, const YAML::Node& original) {
  std::vector<std::pair<std::string, std::string>> out;
  const bool has_original = original && original.IsMap();
  auto keep = [&](const char* key) {
    if (has_original && original[key]) out.emplace_back(key, as_written(original[key]));
  };
  if (v.orthographic) {
    out.emplace_back("projection", "orthographic");
    out.emplace_back("target", vector_text(v.target));
    keep("eye");
    keep("up");
    out.emplace_back("height", number(v.height, 3));
    return out;
  }
  out.emplace_back("target", vector_text(v.target));
  out.emplace_back("elevation", number(v.elevation, 1));
  out.emplace_back("azimuth", number(v.azimuth, 1));
  if (!v.fit) out.emplace_back("distance", number(v.distance, 3));
  out.emplace_back("fov", number(v.fov, 1));
  keep("up");
  if (v.fit) {
    // As written: fit: {content, share: row} keeps its share.
    if (has_original && original["fit"]) {
      keep("fit");
    } else {
      out.emplace_back("fit", "content");
    }
    keep("margin");
  }
  return out;
}

std::string flow_mapping(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string s = "{";
  for (const auto& [k, v] : entries) s += (s.size() > 1 ? ", " : "") + k + ": " + v;
  return s + "}";
}

YAML::Node written_camera(const YAML::Node& doc, size_t panel) {
  if (!doc.IsMap()) return YAML::Node();
  if (const YAML::Node panels = doc["panels"]; panels && panels.IsSequence() && panel < panels.size()) {
    if (panels[panel].IsMap() && panels[panel]["camera"]) return panels[panel]["camera"];
  }
  return doc["camera"] ? doc["camera"] : YAML::Node();
}

void turn_camera(YAML::Node doc, const YAML::Node& written, const std::string& path, size_t panel, const CameraView& view) {
  const YAML::Node panels = doc.IsMap() ? doc["panels"] : YAML::Node();
  if ((panels && (!panels.IsSequence() || panel >= panels.size() || !panels[panel].IsMap())) || (!panels && panel != 0) ||
      !doc.IsMap()) {
    throw scene::SceneError(scene::Position{path, 1, 1}, "the scene has no panel " + std::to_string(panel + 1));
  }
  YAML::Node container = panels ? panels[panel] : doc;
  // Removed first: assigning to the key would change the node it shares with
  // the panels that alias it.
  container.remove("camera");
  container["camera"] = YAML::Load(flow_mapping(camera_entries(view, written_camera(written, panel))));
}

std::string with_camera(const std::string& text, const std::string& path, size_t panel, const CameraView& view) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw error_at(path, e.mark, "the scene is not YAML here (" + e.msg + "); the camera is written into a scene that reads");
  }
  if (!doc.IsMap()) throw scene::SceneError(scene::Position{path, 1, 1}, "a scene is a map; there is no camera to write");
  YAML::Node container = doc;
  if (const YAML::Node panels = doc["panels"]) {
    if (!panels.IsSequence() || panel >= panels.size() || !panels[panel].IsMap()) {
      throw error_at(path, panels.Mark(), "the scene has no panel " + std::to_string(panel + 1) + " to write the camera of");
    }
    container = panels[panel];
  } else if (panel != 0) {
    throw scene::SceneError(scene::Position{path, 1, 1}, "the scene has one panel; there is no panel " + std::to_string(panel + 1));
  }
  const std::string eol = text.find("\r\n") != std::string::npos ? "\r\n" : "\n";
  for (const auto& kv : container) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != "camera") continue;
    const YAML::Node& value = kv.second;
    if (!value.IsMap()) throw error_at(path, value.Mark(), "the camera is not a mapping; there is nothing to replace");
    const auto entries = camera_entries(view, value);
    const size_t start = value_start(text, kv.first);
    // An alias (camera: *cam) shares another panel's camera: this panel gets a
    // mapping of its own in its place, and the others keep the shared one.
    if (start < text.size() && text[start] == '*') {
      return text.substr(0, start) + flow_mapping(entries) + text.substr(alias_end(text, start));
    }
    // An anchored camera (&cam) is the one others share, and a tagged one
    // means something else: neither is rewritten behind the user's back.
    if (start != size_t(value.Mark().pos) || text[start] == '&' || text[start] == '!') {
      throw error_at(path, value.Mark(),
                     "this camera is anchored (shared by the panels that alias it) or tagged; write it by hand");
    }
    if (text[start] == '{') {
      const size_t end = flow_end(text, start);
      if (end == std::string::npos) throw error_at(path, value.Mark(), "the camera's mapping does not end");
      return text.substr(0, start) + flow_mapping(entries) + text.substr(end);
    }
    // A block mapping: one key a line, at the indentation of its first key.
    const int column = value.Mark().column;
    std::string block;
    for (const auto& [k, v] : entries) block += (block.empty() ? "" : eol + std::string(size_t(column), ' ')) + k + ": " + v;
    return text.substr(0, start) + block + text.substr(block_end(text, start, column));
  }
  // No camera of its own: one is added as the panel's (or the scene's) first key.
  const std::string mapping = "camera: " + flow_mapping(camera_entries(view, written_camera(doc, panel)));
  const size_t at = container.Mark().pos;
  if (text[at] == '{') return text.substr(0, at + 1) + mapping + ", " + text.substr(at + 1);
  return text.substr(0, at) + mapping + eol + std::string(size_t(container.Mark().column), ' ') + text.substr(at);
}

}  // namespace geofig::cli
