// The report of a `geofig check` run: per scene, the actual and expected
// images, an amplified difference, a class map (noise / shift / real), the
// per-object findings and a JSON report; one HTML page for the whole run
// with side-by-side, difference and flicker views and, for each failure,
// the command that accepts the candidate.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "golden/compare.h"
#include "golden/objects.h"

namespace geofig::golden {

enum class Status { passed, failed, missing_golden, error };
const char* to_string(Status s);

struct SceneResult {
  std::string name;        // the scene's stem: its golden is NAME.png
  std::string scene;       // the scene file
  Status status = Status::passed;
  bool exact = false;      // passed by an approved digest
  std::string message;     // error, or why it failed
  std::string digest;      // of the actual pixels
  long noise = 0, shift = 0, real = 0, pixels = 0;
  std::vector<ObjectFinding> objects;
  // A vector figure's raster (NAME is `stem.pdf`), judged against the PNG's
  // golden; accepting it approves its raster's digest, the golden stays.
  bool vector = false;
};

// Writes report_dir/NAME/{actual,expected,diff,classes,ids}.png and report.json.
void write_scene_report(const std::filesystem::path& report_dir, const SceneResult& r, const Pixels& actual,
                        const std::vector<uint32_t>& actual_ids, const std::map<int, std::string>& names,
                        const Pixels* expected, const Comparison* c);

// Removes report_dir/NAME, a scene's report, when it is one (it has report.json).
void remove_scene_report(const std::filesystem::path& report_dir, const std::string& name);

// After a run that passed: removes the run's page and environment file, and
// the report directory itself when nothing else is left in it.
void remove_run_report(const std::filesystem::path& report_dir);

// The scenes whose candidates a report holds: every NAME/report.json under
// report_dir, or one level deeper (ctest's per-test report folders), whose
// status is not passed. Each with the report directory it is in.
struct Candidate {
  std::string name;
  std::filesystem::path report_dir;
  bool vector = false;  // a vector figure's raster (report.json's "vector")
};

// Whether a scene's report.json is a vector figure's.
bool report_is_vector(const std::filesystem::path& json);
std::vector<Candidate> failed_candidates(const std::filesystem::path& report_dir);

// One page for many runs, as a ctest run of geofig_add_golden_tests leaves
// them (report_dir/TEST/index.html, a check's page each): the text of
// report_dir/index.html, linking each with the status and message of every
// figure it failed, and how many it links (none: an empty text). nullopt,
// with `error`, where report_dir is one check's own report (it has the run's
// environment.txt), whose page it must not replace.
std::optional<std::string> summary_page(const std::filesystem::path& report_dir, int& linked, std::string& error);

// Writes report_dir/index.html for the run.
void write_run_report(const std::filesystem::path& report_dir, const std::vector<SceneResult>& results,
                      const std::filesystem::path& golden_dir, const std::string& environment);

}  // namespace geofig::golden
