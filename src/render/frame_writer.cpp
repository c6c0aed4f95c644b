#include "render/frame_writer.h"

#include <csignal>
#include <cstdlib>
#include <cstring>

#include "base/process_profile.h"

namespace geofig::render {

namespace {
// GEOFIG_FAULT=<key>K: K, or -1 when the variable names another fault or none.
long fault_after(const char* key) {
  const char* f = std::getenv("GEOFIG_FAULT");
  if (!f || std::strncmp(f, key, std::strlen(key)) != 0) return -1;
  return std::strtol(f + std::strlen(key), nullptr, 10);
}
}  // namespace

FrameWriter::FrameWriter(size_t max_queued)
    : max_queued_(max_queued),
      kill_after_(fault_after("kill-after-files:")),
      stop_after_(fault_after("stop-after-files:")),
      worker_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FrameWriter::submit(std::filesystem::path path, Image image, double dpi, PngText text,
                         std::function<void()> written) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(Job{std::move(path), std::move(image), dpi, std::move(text), std::move(written)});
  changed_.notify_all();
}

void FrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

size_t FrameWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void FrameWriter::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    try {
      auto fault = [this] {
        if (kill_after_ >= 0 && long(written()) >= kill_after_) std::raise(SIGKILL);
      };
      base::ProfiledPhase encoding("png encode");
      const std::vector<uint8_t> png = encode_png(job.image, job.dpi, job.text);
      encoding.stop();
      base::ProfiledPhase writing("png write");
      write_file_atomically(job.path, png, fault);
      writing.stop();
      {
        std::lock_guard lock(mutex_);
        ++written_;
      }
      if (job.written) job.written();
      if (stop_after_ >= 0 && long(written()) == stop_after_) std::raise(SIGSTOP);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    changed_.notify_all();
  }
}

}  // namespace geofig::render
