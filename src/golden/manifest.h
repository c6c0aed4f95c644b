// The approved digests of a golden image: a text file beside it
// (NAME.digests), one digest per line followed by a note (the platform that
// rendered it and why it was accepted). A second platform's rendering is
// approved by adding its digest, without loosening any threshold. Accepting
// a new rendering on a platform supersedes that platform's earlier digests:
// they stay in the file as comments (the history of the golden) but are no
// longer approved, so the code cannot drift back to an old image unnoticed.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace geofig::golden {

std::set<std::string> read_approved_digests(const std::filesystem::path& manifest);

// Records `digest` as approved for `environment` with its reason, after
// turning the digests earlier recorded for the same environment into
// "# superseded:" comments. Returns false when the file cannot be written.
bool record_approval(const std::filesystem::path& manifest, const std::string& name, const std::string& digest,
                     const std::string& environment, const std::string& reason);

}  // namespace geofig::golden
