// The worker pool on its own, and a job whose work throws.
#include "manobra/mission/workers.h"

#include <atomic>
#include <condition_variable>
#include <mutex>

#include "engine_util.h"

namespace manobra::mission::test {
namespace {

TEST(Workers, RunsEveryPostedTask) {
  std::atomic<int> sum{0};
  {
    WorkerPool pool(2);
    EXPECT_EQ(pool.size(), 2u);
    std::mutex m;
    std::condition_variable cv;
    int done = 0;
    for (int i = 1; i <= 100; ++i)
      pool.post({[&, i] {
                   sum += i;
                   std::lock_guard lock(m);
                   ++done;
                   cv.notify_one();
                 },
                 {}});
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return done == 100; });
  }
  EXPECT_EQ(sum.load(), 5050);
}

TEST(Workers, ShutdownFinishesTheRunningTaskAndDropsTheQueuedOnes) {
  std::atomic<bool> release{false};
  std::atomic<bool> started{false};
  std::atomic<int> ran{0};
  std::atomic<int> dropped{0};
  std::thread releaser;
  {
    WorkerPool pool(1);
    pool.post({[&] {
                 started = true;
                 while (!release) std::this_thread::yield();
                 ++ran;
               },
               [&] { ++dropped; }});
    while (!started) std::this_thread::yield();
    for (int i = 0; i < 3; ++i) pool.post({[&] { ++ran; }, [&] { ++dropped; }});
    EXPECT_EQ(pool.queued(), 3u);
    releaser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      release = true;
    });
  }  // the destructor waits for the running task
  releaser.join();
  EXPECT_EQ(ran.load(), 1);
  EXPECT_EQ(dropped.load(), 3);
}

TEST(Workers, AJobThatThrowsIsFailedWithItsMessage) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="slow" JOB="0.2" THROW="1"></MAC> <TTRANS="failed" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  ASSERT_EQ(times(r.events, "job_failed"), std::vector<Micros>{0.2_s});
  for (const auto& e : r.events) {
    if (e.event == "job_failed") {
      EXPECT_EQ(e.message, "planner exploded");
    }
  }
  // Seen at the step at 0.2 (actions first), so `failed` fires at 0.2 too.
  EXPECT_EQ(times(r.events, "transition"), std::vector<Micros>{0.2_s});
}

}  // namespace
}  // namespace manobra::mission::test
