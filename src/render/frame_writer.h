// Encodes and writes PNG files on a second thread while the caller renders
// the next image: on two cores, rendering and PNG encoding overlap. The queue
// is bounded, so memory stays flat however many frames go through.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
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
  void submit(std::filesystem::path path, Image image, double dpi, PngText text = {});

  // Waits until everything is written; rethrows the first error.
  void finish();

  size_t written() const;

 private:
  struct Job {
    std::filesystem::path path;
    Image image;
    double dpi;
    PngText text;
  };
  void run();

  size_t max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false, closing_ = false;
  size_t written_ = 0;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace geofig::render
