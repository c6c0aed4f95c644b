// Diagnostics of the scene language: file:line:col: error: what is wrong.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace geofig::scene {

struct Position {
  std::string file;
  int line = 0, column = 0;  // 1-based; 0 when unknown
};

// Bad input in a scene: thrown by the loader and evaluator, caught by the
// command, printed as `file:line:col: error: message`, exit status 1.
class SceneError : public std::runtime_error {
 public:
  SceneError(Position at, std::string message)
      : std::runtime_error(message), at_(std::move(at)), message_(std::move(message)) {}
  const Position& at() const { return at_; }
  const std::string& message() const { return message_; }
  std::string formatted() const;

 private:
  Position at_;
  std::string message_;
};

// The closest of `candidates` to `word`, for "did you mean"; empty when none is close.
std::string closest(const std::string& word, std::initializer_list<const char*> candidates);
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace geofig::scene
