// Encodes and writes PNG files on a second thread while the caller renders
// the next image: on two cores, rendering and PNG encoding overlap. The queue
// is bounded, so memory stays flat however many frames go through. A file's
// `written` callback runs once it is in place (renamed), never before, so a
// "wrote FILE" line is never printed for a file a full disk refused.
//
// Fault injection for tests, documented in docs/limits.md:
// GEOFIG_FAULT=kill-after-files:K kills this process with SIGKILL when the
// temporary file of its (K+1)-th file is complete but not yet renamed: K
// files are whole, and one temporary file is left, as a kill -9 mid-write
// leaves it — at the same point on every machine, fast or slow.
// GEOFIG_FAULT=stop-after-files:K stops it (SIGSTOP) once its K-th file is in
// place: a test can then signal it, or its parent, at a known moment.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>

#include "render/image.h"
#include "render/png.h"

namespace geofig::render {

class FrameWriter {
 public:
  explicit FrameWriter(size_t max_queued = 2);
  ~FrameWriter();  // finishes the queue; errors are dropped (call finish() to see them)
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues one image; blocks while the queue is full. Rethrows an earlier
  // write error here, so a failing disk stops the batch promptly.
  void submit(std::filesystem::path path, Image image, double dpi, PngText text = {},
              std::function<void()> written = {});

  // Waits until everything is written; rethrows the first error.
  void finish();

  size_t written() const;

 private:
  struct Job {
    std::filesystem::path path;
    Image image;
    double dpi;
    PngText text;
    std::function<void()> written;
  };
  void run();

  size_t max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false, closing_ = false;
  size_t written_ = 0;
  long kill_after_ = -1;  // GEOFIG_FAULT=kill-after-files:K, or -1
  long stop_after_ = -1;  // GEOFIG_FAULT=stop-after-files:K, or -1
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace geofig::render
