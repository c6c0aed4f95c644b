#include "cli/framing_warnings.h"

#include <algorithm>

#include "render/label_compositor.h"

namespace geofig::cli {

std::set<int> framed_labels(std::span<const draw::SeenFigure> figures) {
  std::set<int> framed;
  for (const draw::SeenFigure& f : figures) {
    for (const draw::FramingNote& n : f.framing) framed.insert(n.object_id);
  }
  return framed;
}

std::vector<std::string> without_framed_clips(std::vector<std::string> warnings, const draw::DrawList& list,
                                              const std::set<int>& framed) {
  if (framed.empty()) return warnings;
  std::set<std::string> said;
  for (const draw::Panel& p : list.panels) {
    for (const draw::Label& l : p.labels) {
      if (framed.count(l.object_id)) said.insert(render::clipped_label_warning(l));
    }
  }
  std::erase_if(warnings, [&](const std::string& w) { return said.count(w) > 0; });
  return warnings;
}

void print_framing_notes(const draw::SeenFigure& seen, const std::string& scene, const std::string& suffix,
                         std::FILE* messages) {
  for (const draw::FramingNote& n : seen.framing) {
    const auto at = seen.list.object_at.find(n.object_id);
    std::fprintf(messages, "%s: warning: %s%s\n", at == seen.list.object_at.end() ? scene.c_str() : at->second.c_str(),
                 n.message.c_str(), suffix.c_str());
  }
}

}  // namespace geofig::cli
