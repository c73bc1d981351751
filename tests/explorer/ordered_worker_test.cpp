#include "fpx/explorer/sim/ordered_worker.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fpx::explorer {
namespace {

class OrderedWorkerTest : public ::testing::TestWithParam<bool> {};

TEST_P(OrderedWorkerTest, RunsEveryJobInSubmissionOrderBeforeDrainReturns) {
  std::vector<int> done;  // written by the jobs only, read after drain()
  OrderedWorker worker(GetParam(), 2);
  for (int k = 0; k < 200; ++k) worker.submit([&done, k] { done.push_back(k); });
  worker.drain();
  ASSERT_EQ(done.size(), 200u);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(done[static_cast<std::size_t>(k)], k);
  worker.submit([&done] { done.push_back(-1); });
  worker.finish();
  EXPECT_EQ(done.back(), -1);
}

INSTANTIATE_TEST_SUITE_P(Threads, OrderedWorkerTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "worker" : "caller"; });

}  // namespace
}  // namespace fpx::explorer
