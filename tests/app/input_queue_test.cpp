#include "app/input_queue.h"

#include <gtest/gtest.h>

namespace {

app::InputEvent key(int code) {
  app::InputEvent e;
  e.kind = app::InputEvent::Kind::kKey;
  e.code = code;
  return e;
}

TEST(InputQueue, HandsBackEveryEventOnceInOrder) {
  app::InputQueue q;
  app::InputEvent out;
  EXPECT_FALSE(q.pop(&out));
  for (int i = 0; i < 5; ++i) q.push(key(i));
  EXPECT_EQ(q.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(q.pop(&out));
    EXPECT_EQ(out.code, i);
  }
  EXPECT_FALSE(q.pop(&out));
  EXPECT_EQ(q.dropped(), 0u);
}

// A stalled frame that outlasts the ring loses the oldest events and counts them.
TEST(InputQueue, WhenFullTheOldestEventsAreDroppedAndCounted) {
  app::InputQueue q;
  const int n = static_cast<int>(app::InputQueue::kCapacity) + 10;
  for (int i = 0; i < n; ++i) q.push(key(i));
  EXPECT_EQ(q.size(), app::InputQueue::kCapacity);
  EXPECT_EQ(q.dropped(), 10u);
  app::InputEvent out;
  ASSERT_TRUE(q.pop(&out));
  EXPECT_EQ(out.code, 10);
  int last = -1;
  while (q.pop(&out)) last = out.code;
  EXPECT_EQ(last, n - 1);
}

}  // namespace
