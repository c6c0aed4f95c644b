#include "golden/report.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace geofig::golden {

const char* to_string(Status s) {
  switch (s) {
    case Status::passed: return "passed";
    case Status::failed: return "failed";
    case Status::missing_golden: return "missing golden";
    case Status::error: return "error";
  }
  return "?";
}

namespace {

std::string escape(const std::string& s, bool json) {
  std::string o;
  for (char c : s) {
    if (json && (c == '"' || c == '\\')) o += '\\';
    if (!json && c == '<') { o += "&lt;"; continue; }
    if (!json && c == '>') { o += "&gt;"; continue; }
    if (!json && c == '&') { o += "&amp;"; continue; }
    if (!json && c == '"') { o += "&quot;"; continue; }
    o += c;
  }
  return o;
}

Pixels amplified_difference(const Pixels& a, const Pixels& e) {
  Pixels d = a;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgba[i + size_t(c)]) - int(e.rgba[i + size_t(c)])));
    const uint8_t v = uint8_t(255 - std::min(255, 8 * m));
    d.rgba[i] = d.rgba[i + 1] = d.rgba[i + 2] = v;
    d.rgba[i + 3] = 255;
  }
  return d;
}

Pixels class_map(const Comparison& c, int w, int h) {
  Pixels p;
  p.width = w;
  p.height = h;
  p.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < c.classes.size(); ++i) {
    uint8_t rgb[3] = {255, 255, 255};
    switch (c.classes[i]) {
      case PixelClass::same: break;
      case PixelClass::noise: rgb[0] = rgb[1] = rgb[2] = 215; break;
      case PixelClass::shift: rgb[0] = 255; rgb[1] = 190; rgb[2] = 0; break;
      case PixelClass::real: rgb[0] = 215; rgb[1] = 30; rgb[2] = 30; break;
    }
    for (int k = 0; k < 3; ++k) p.rgba[4 * i + size_t(k)] = rgb[k];
    p.rgba[4 * i + 3] = 255;
  }
  return p;
}

}  // namespace

void write_scene_report(const std::filesystem::path& report_dir, const SceneResult& r, const Pixels& actual,
                        const std::vector<uint32_t>& actual_ids, const std::map<int, std::string>& names,
                        const Pixels* expected, const Comparison* c) {
  const auto dir = report_dir / r.name;
  std::filesystem::create_directories(dir);
  if (!actual.rgba.empty()) write_png(actual, dir / "actual.png");
  if (!actual_ids.empty()) write_png(ids_to_pixels(actual_ids, actual.width, actual.height), dir / "ids.png");
  write_names(dir / "names.txt", names);
  if (expected) write_png(*expected, dir / "expected.png");
  if (expected && c && c->size_matches) {
    write_png(amplified_difference(actual, *expected), dir / "diff.png");
    write_png(class_map(*c, actual.width, actual.height), dir / "classes.png");
  }
  std::ofstream j(dir / "report.json");
  j << "{\n  \"scene\": \"" << escape(r.scene, true) << "\",\n  \"status\": \"" << to_string(r.status)
    << "\",\n  \"exact\": " << (r.exact ? "true" : "false") << ",\n  \"vector\": " << (r.vector ? "true" : "false")
    << ",\n  \"message\": \"" << escape(r.message, true)
    << "\",\n  \"digest\": \"" << r.digest << "\",\n  \"pixels\": " << r.pixels << ",\n  \"noise\": " << r.noise
    << ",\n  \"shift\": " << r.shift << ",\n  \"real\": " << r.real << ",\n  \"objects\": [";
  for (size_t i = 0; i < r.objects.size(); ++i) {
    const auto& o = r.objects[i];
    j << (i ? "," : "") << "\n    {\"id\": " << o.id << ", \"name\": \"" << escape(o.name, true) << "\", \"verdict\": \""
      << to_string(o.verdict) << "\", \"expected_pixels\": " << o.expected_pixels << ", \"actual_pixels\": "
      << o.actual_pixels << ", \"shifted\": " << o.shifted << ", \"real\": " << o.real << "}";
  }
  j << "\n  ]\n}\n";
}

void remove_scene_report(const std::filesystem::path& report_dir, const std::string& name) {
  std::error_code ec;
  if (std::filesystem::exists(report_dir / name / "report.json", ec)) std::filesystem::remove_all(report_dir / name, ec);
}

void remove_run_report(const std::filesystem::path& report_dir) {
  std::error_code ec;
  std::filesystem::remove(report_dir / "index.html", ec);
  std::filesystem::remove(report_dir / "environment.txt", ec);
  if (std::filesystem::is_directory(report_dir, ec) && std::filesystem::is_empty(report_dir, ec)) {
    std::filesystem::remove(report_dir, ec);
  }
}

namespace {
// The status a scene report records ("failed", "missing golden", …).
// The value of a top-level field of a report.json, as written above (one a line).
std::string recorded_field(const std::filesystem::path& json, const std::string& key) {
  std::ifstream in(json);
  std::string line;
  const std::string tag = "\"" + key + "\": ";
  while (std::getline(in, line)) {
    const auto at = line.find(tag);
    if (at == std::string::npos) continue;
    std::string v = line.substr(at + tag.size());
    while (!v.empty() && (v.back() == ',' || v.back() == ' ')) v.pop_back();
    if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.find('"', 1) - 1);
    return v;
  }
  return "";
}
std::string recorded_status(const std::filesystem::path& json) { return recorded_field(json, "status"); }

// A failure's message for its page, less the findings it ends with: the page
// lists those below it, once.
std::string headline(const SceneResult& r) {
  const bool listed = std::any_of(r.objects.begin(), r.objects.end(), [](const ObjectFinding& o) { return o.verdict != Verdict::unchanged; });
  return listed ? r.message.substr(0, r.message.find("; ")) : r.message;
}
}  // namespace

bool report_is_vector(const std::filesystem::path& json) { return recorded_field(json, "vector") == "true"; }

std::vector<Candidate> failed_candidates(const std::filesystem::path& report_dir) {
  std::vector<Candidate> out;
  std::error_code ec;
  auto look_in = [&](const std::filesystem::path& dir, auto& self, int depth) -> void {
    if (!std::filesystem::is_directory(dir, ec)) return;
    std::vector<std::filesystem::path> subdirs;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (e.is_directory()) subdirs.push_back(e.path());
    }
    std::sort(subdirs.begin(), subdirs.end());
    for (const auto& d : subdirs) {
      const auto json = d / "report.json";
      if (std::filesystem::exists(json, ec)) {
        const std::string status = recorded_status(json);
        if (status != "passed" && status != "error" && std::filesystem::exists(d / "actual.png", ec)) {
          out.push_back(Candidate{d.filename().string(), dir, report_is_vector(json)});
        }
      } else if (depth > 0) {
        self(d, self, depth - 1);
      }
    }
  };
  look_in(report_dir, look_in, 1);
  return out;
}

std::optional<std::string> summary_page(const std::filesystem::path& report_dir, int& linked, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  linked = 0;
  if (fs::exists(report_dir / "environment.txt", ec)) {
    error = (report_dir / "index.html").string() + " is the page of one check, not of a run of many; name the folder above it";
    return std::nullopt;
  }
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(report_dir, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "index.html", ec)) runs.push_back(e.path());
  }
  std::sort(runs.begin(), runs.end());
  if (runs.empty()) return std::string();
  std::ostringstream h;
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>geofig checks</title>\n"
       "<style>body { font-family: sans-serif; margin: 2em; color: #222; } .failed { color: #c0392b; }</style>\n"
       "</head><body>\n<h1>geofig checks: "
    << runs.size() << " with failures</h1>\n<ul>\n";
  for (const fs::path& run : runs) {
    const std::string name = run.filename().string();
    h << "<li><a href=\"" << escape(name, false) << "/index.html\">" << escape(name, false) << "</a>\n<ul>\n";
    std::vector<fs::path> scenes;
    for (const auto& e : fs::directory_iterator(run, ec)) {
      if (e.is_directory() && fs::exists(e.path() / "report.json", ec)) scenes.push_back(e.path());
    }
    std::sort(scenes.begin(), scenes.end());
    for (const fs::path& scene : scenes) {
      const fs::path json = scene / "report.json";
      h << "<li><a href=\"" << escape(name + "/index.html#" + scene.filename().string(), false) << "\">"
        << escape(scene.filename().string(), false) << "</a> <span class=\"failed\">" << escape(recorded_field(json, "status"), false)
        << "</span>: " << escape(recorded_field(json, "message"), false) << "</li>\n";
    }
    h << "</ul></li>\n";
  }
  h << "</ul>\n<p>Accept every failure at once: <code>geofig accept --all --report " << escape(report_dir.string(), false)
    << " --golden DIR --reason \"...\"</code></p>\n</body></html>\n";
  linked = int(runs.size());
  return h.str();
}

void write_run_report(const std::filesystem::path& report_dir, const std::vector<SceneResult>& results,
                      const std::filesystem::path& golden_dir, const std::string& environment) {
  std::filesystem::create_directories(report_dir);
  std::ofstream h(report_dir / "index.html");
  const long failures = std::count_if(results.begin(), results.end(), [](const SceneResult& r) { return r.status != Status::passed; });
  h << R"(<!doctype html>
<html><head><meta charset="utf-8"><title>geofig check</title>
<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
.passed { color: #2a7d2a; } .failed, .error, .missing { color: #c0392b; }
.failure { border: 1px solid #ccc; border-radius: 6px; padding: 1em; margin: 1em 0; }
.views button { margin-right: .4em; } .views button.active { font-weight: bold; background: #dde; }
.view { display: none; } .view.active { display: block; }
.view img { max-width: 100%; border: 1px solid #ddd; }
.view.side figure { display: inline-block; width: 48%; margin: 0 1% 0 0; vertical-align: top; }
figcaption { font-weight: bold; margin-bottom: .3em; }
.view.flicker img, .view.diff img, .view.classes img { max-width: 90%; }
code { background: #f4f4f4; padding: .2em .4em; }
td, th { text-align: left; padding: .1em .8em .1em 0; }
</style></head><body>
)";
  h << "<h1>geofig check: <span id=\"summary\" class=\"" << (failures ? "failed" : "passed") << "\">" << failures << " of "
    << results.size() << " failed</span></h1>\n<p>" << escape(environment, false) << "</p>\n<table id=\"scenes\">\n";
  for (const auto& r : results) {
    h << "<tr><td><a href=\"#" << escape(r.name, false) << "\">" << escape(r.name, false) << "</a></td><td class=\""
      << (r.status == Status::passed ? "passed" : "failed") << "\">" << to_string(r.status) << (r.exact ? " (exact)" : "")
      << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const auto& r : results) {
    if (r.status == Status::passed) continue;
    const std::string n = escape(r.name, false);
    h << "<section class=\"failure\" id=\"" << n << "\" data-name=\"" << n << "\">\n<h2>" << n << " <small class=\"failed\">"
      << to_string(r.status) << "</small></h2>\n<p>" << escape(r.scene, false) << ": " << escape(headline(r), false) << "</p>\n";
    if (r.status == Status::error) {
      h << "</section>\n";
      continue;
    }
    h << "<p>" << r.real << " real, " << r.shift << " shifted, " << r.noise << " noise pixels of " << r.pixels << "</p>\n";
    h << "<ul class=\"findings\">\n";
    for (const std::string& finding : finding_sentences(r.objects)) h << "<li class=\"finding\">" << escape(finding, false) << "</li>\n";
    const long unchanged = std::count_if(r.objects.begin(), r.objects.end(), [](const ObjectFinding& o) { return o.verdict == Verdict::unchanged; });
    h << "<li>" << unchanged << " objects unchanged</li>\n</ul>\n";
    h << "<div class=\"views\"><button data-view=\"side\">side by side</button><button data-view=\"diff\">difference</button>"
         "<button data-view=\"classes\">classes</button><button data-view=\"flicker\">flicker</button></div>\n";
    const bool has_expected = r.status != Status::missing_golden;
    h << "<div class=\"view side\">"
      << (has_expected ? "<figure><figcaption>expected (the golden)</figcaption><img alt=\"expected\" src=\"" + n +
                             "/expected.png\"></figure>"
                       : std::string("<figure><figcaption>expected</figcaption><p>no golden yet</p></figure>"))
      << "<figure><figcaption>actual (the candidate)</figcaption><img alt=\"actual\" src=\"" << n
      << "/actual.png\"></figure></div>\n";
    h << "<div class=\"view diff\">" << (has_expected ? "<img alt=\"difference\" src=\"" + n + "/diff.png\">" : std::string()) << "</div>\n";
    h << "<div class=\"view classes\">" << (has_expected ? "<img alt=\"classes\" src=\"" + n + "/classes.png\">" : std::string())
      << "<p>white: same; grey: noise; yellow: shifted by a pixel; red: real</p></div>\n";
    h << "<div class=\"view flicker\"><img class=\"flicker-image\" alt=\"flicker\" src=\"" << n << "/actual.png\" data-a=\"" << n
      << "/actual.png\" data-b=\"" << n << "/" << (has_expected ? "expected" : "actual") << ".png\"></div>\n";
    h << "<p>Accept the candidate (only after looking at it):<br><code class=\"accept\">geofig accept " << n << " --golden "
      << escape(golden_dir.string(), false) << " --report " << escape(report_dir.string(), false)
      << " --reason \"…why it is right…\"</code></p>\n</section>\n";
  }
  h << R"(<script>
// Views per failure; #NAME/VIEW in the address opens one (so the page can be linked to, and tested).
function show(section, view) {
  section.querySelectorAll('.view').forEach(v => v.classList.toggle('active', v.classList.contains(view)));
  section.querySelectorAll('.views button').forEach(b => b.classList.toggle('active', b.dataset.view === view));
  section.dataset.view = view;
}
document.querySelectorAll('section.failure').forEach(s => {
  s.querySelectorAll('.views button').forEach(b => b.addEventListener('click', () => show(s, b.dataset.view)));
  show(s, 'side');
});
function fromHash() {
  const [name, view] = decodeURIComponent(location.hash.slice(1)).split('/');
  const s = document.getElementById(name);
  if (s && view) show(s, view);
}
window.addEventListener('hashchange', fromHash);
fromHash();
setInterval(() => document.querySelectorAll('.view.flicker.active img').forEach(i => {
  i.src = i.getAttribute('src') === i.dataset.a ? i.dataset.b : i.dataset.a;
}), 500);
</script>
</body></html>
)";
}

}  // namespace geofig::golden
