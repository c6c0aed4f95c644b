// The end of a command whose files are all in place: exit at once, without
// tearing down what the kernel takes back anyway.
#pragma once

namespace geofig::cli {

// Flushes standard output and error, prints GEOFIG_PROFILE's process line
// for `command`, and ends the process with `status` — skipping destructors
// and exit handlers: the GL context's teardown (joining llvmpipe's threads,
// freeing its JIT's code), the fonts, the heap's buffers and the unmapping
// of every library, which on these machines is 10 ms or more of a one-figure
// run. Call it only once every file the command writes is renamed into place
// and every message printed. Under a sanitizer it returns normally through
// exit(), so that the leak check still runs.
[[noreturn]] void exit_without_teardown(const char* command, int status);

}  // namespace geofig::cli
