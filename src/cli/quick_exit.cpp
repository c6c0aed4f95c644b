#include "cli/quick_exit.h"

#include <cstdio>
#include <cstdlib>

#include "base/process_profile.h"
#include "base/sanitizers.h"

namespace geofig::cli {

void exit_without_teardown(const char* command, int status) {
  base::ProcessProfile::get().print(command);
  std::fflush(stdout);
  std::fflush(stderr);
  if (base::kAddressSanitizer) std::exit(status);
  // Mesa writes its shader cache from a queue thread, each entry into a
  // temporary file renamed into place: an entry cut short here leaves no
  // broken one behind, only a program that a later run compiles again.
  std::_Exit(status);
}

}  // namespace geofig::cli
