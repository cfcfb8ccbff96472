#pragma once
// The editor's input as a queue of events: GLFW's callbacks append every key, mouse button,
// cursor move and scroll as it arrives, and the frame handles each once, in order, at the
// position it happened. A press and release between two frames (a slow frame, a quick click)
// is still a click. No GLFW here: codes and actions are GLFW's numbers, carried as ints.

#include <array>
#include <cstddef>
#include <cstdint>

namespace app {

struct InputEvent {
  enum class Kind : uint8_t { kKey, kButton, kCursor, kScroll };
  Kind kind = Kind::kCursor;
  int code = 0;    // kKey: the GLFW key; kButton: the GLFW mouse button
  int action = 0;  // GLFW_PRESS (1), GLFW_RELEASE (0) or GLFW_REPEAT (2)
  int mods = 0;    // GLFW modifier bits (shift 1, control 2, alt 4)
  // kCursor and kButton: the cursor in window pixels from the top-left; kScroll: the offsets.
  double x = 0.0, y = 0.0;
};

// A fixed ring of events: push never allocates; when it is full the oldest event is dropped and
// counted, so a stalled frame loses the earliest input, never the newest.
class InputQueue {
 public:
  static constexpr size_t kCapacity = 512;

  void push(const InputEvent& event);
  // Takes the oldest event into `out`; returns false when the queue is empty.
  bool pop(InputEvent* out);
  size_t size() const { return count_; }
  // Events dropped because the queue was full, since construction.
  uint64_t dropped() const { return dropped_; }

 private:
  std::array<InputEvent, kCapacity> events_{};
  size_t head_ = 0, count_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace app
