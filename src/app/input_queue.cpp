#include "app/input_queue.h"

namespace app {

void InputQueue::push(const InputEvent& event) {
  if (count_ == kCapacity) {
    head_ = (head_ + 1) % kCapacity;
    --count_;
    ++dropped_;
  }
  events_[(head_ + count_) % kCapacity] = event;
  ++count_;
}

bool InputQueue::pop(InputEvent* out) {
  if (count_ == 0) return false;
  *out = events_[head_];
  head_ = (head_ + 1) % kCapacity;
  --count_;
  return true;
}

}  // namespace app
