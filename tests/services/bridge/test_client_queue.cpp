#include "bridge/client_queue.hpp"

#include <gtest/gtest.h>

namespace slamnav::bridge {
namespace {

QueuedFrame frame(uint32_t channel, size_t bytes, char fill = 'x') {
  return {channel, std::string(bytes, fill)};
}

TEST(ClientQueue, WhenFullTheOldestFramesAreDroppedAndCounted) {
  ClientQueue q(100, 1e9, 1e9);
  q.push(frame(1, 40, 'a'), false);
  q.push(frame(1, 40, 'b'), false);
  q.push(frame(1, 40, 'c'), false);
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.queued_bytes(), 80u);
  EXPECT_EQ(q.dropped(), 1u);
  EXPECT_EQ(q.pop(0.0)->bytes[0], 'b');
  EXPECT_EQ(q.pop(0.0)->bytes[0], 'c');
  EXPECT_FALSE(q.pop(0.0));
}

TEST(ClientQueue, ANewerFrameReplacesTheWaitingOneOfItsChannelOnly) {
  ClientQueue q(1000, 1e9, 1e9);
  q.push(frame(1, 10, 'a'), true);
  q.push(frame(2, 10, 's'), false);
  q.push(frame(1, 10, 'b'), true);
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.dropped(), 1u);
  EXPECT_EQ(q.pop(0.0)->bytes[0], 's');
  EXPECT_EQ(q.pop(0.0)->bytes[0], 'b');
}

TEST(ClientQueue, AFrameBiggerThanTheWholeQueueIsDroppedAndKeepsTheOthers) {
  ClientQueue q(100, 1e9, 1e9);
  q.push(frame(1, 50), false);
  q.push(frame(1, 101), false);
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.dropped(), 1u);
}

TEST(ClientQueue, TheBudgetPacesFramesAtItsRate) {
  ClientQueue q(1 << 20, 1000.0, 500.0);                      // 1000 B/s, bursts of 500 B
  for (int i = 0; i < 50; ++i) q.push(frame(1, 200), false);  // 10 kB
  size_t sent = 0;
  for (double t = 0.0; t <= 5.0 + 1e-9; t += 0.01)
    while (auto f = q.pop(t)) sent += f->bytes.size();
  // 5 s at 1000 B/s, plus the 500 B burst and one frame over the budget at most.
  EXPECT_GE(sent, 1000u * 5 - 200);
  EXPECT_LE(sent, 500u + 200 + 1000u * 5);
  EXPECT_FALSE(q.empty());
}

TEST(ClientQueue, AFrameLargerThanTheBurstStillLeavesWhenTheBudgetIsPositive) {
  ClientQueue q(1 << 20, 100.0, 50.0);
  q.push(frame(1, 1000), false);
  q.push(frame(1, 10), false);
  EXPECT_TRUE(q.pop(0.0));
  EXPECT_FALSE(q.pop(1.0));  // the budget is 950 B in debt: 9.5 s to refill
  EXPECT_TRUE(q.pop(10.0));
}

}  // namespace
}  // namespace slamnav::bridge
