// Multi-tick semantic tests of the decorators (scripted leaves, injected time).
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

using bt_test::expect_steps;
using bt_test::make_run;

TEST(Inverter, SwapsAndPassesRunning) {
  auto run = make_run("<Inverter><A/></Inverter>",
                      R"({"A": {"returns": ["RUNNING", "SUCCESS", "FAILURE"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"FAILURE", {"A:run:SUCCESS"}},
                      {"SUCCESS", {"A:start:FAILURE"}}});
}

TEST(ForceSuccessFailure, OverrideFinishedStatus) {
  auto s = make_run("<ForceSuccess><A/></ForceSuccess>",
                    R"({"A": {"returns": ["RUNNING", "FAILURE"]}})");
  expect_steps(*s, {{"RUNNING", {"A:start:RUNNING"}}, {"SUCCESS", {"A:run:FAILURE"}}});
  auto f = make_run("<ForceFailure><A/></ForceFailure>", R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*f, {{"FAILURE", {"A:start:SUCCESS"}}});
}

TEST(ForceRunning, AlwaysRunningAndRestartsFinishedChild) {
  auto run = make_run("<ForceRunning><A/></ForceRunning>",
                      R"({"A": {"returns": ["SUCCESS", "FAILURE", "RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"A:start:FAILURE"}},
                      {"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}}});
}

TEST(Repeat, SynchronousCyclesYieldBetweenTicks) {
  auto run =
      make_run(R"(<Repeat num_cycles="3"><A/></Repeat>)", R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"A:start:SUCCESS"}},
                      {"SUCCESS", {"A:start:SUCCESS"}}});
}

TEST(Repeat, AsynchronousChildRestartsInSameTick) {
  auto run = make_run(R"(<Repeat num_cycles="2"><A/></Repeat>)",
                      R"({"A": {"returns": ["RUNNING", "SUCCESS", "RUNNING", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:SUCCESS", "A:start:RUNNING"}},
                      {"SUCCESS", {"A:run:SUCCESS"}}});
}

TEST(Repeat, FailureStopsAndResetsCount) {
  auto run = make_run(R"(<Repeat num_cycles="2"><A/></Repeat>)",
                      R"({"A": {"returns": ["SUCCESS", "FAILURE", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"FAILURE", {"A:start:FAILURE"}},
                      {"RUNNING", {"A:start:SUCCESS"}},
                      {"SUCCESS", {"A:start:SUCCESS"}}});
}

TEST(RetryUntilSuccessful, ReticksAfterFailure) {
  auto run = make_run(R"(<RetryUntilSuccessful num_attempts="3"><A/></RetryUntilSuccessful>)",
                      R"({"A": {"returns": ["FAILURE", "FAILURE", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:FAILURE"}},
                      {"RUNNING", {"A:start:FAILURE"}},
                      {"SUCCESS", {"A:start:SUCCESS"}}});
}

TEST(RetryUntilSuccessful, GivesUpAfterNumAttempts) {
  auto run = make_run(R"(<RetryUntilSuccessful num_attempts="2"><A/></RetryUntilSuccessful>)",
                      R"({"A": {"returns": ["RUNNING", "FAILURE", "RUNNING", "FAILURE"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:FAILURE", "A:start:RUNNING"}},
                      {"FAILURE", {"A:run:FAILURE"}}});
}

TEST(KeepRunningUntilFailure, RunsUntilFailure) {
  auto run = make_run("<KeepRunningUntilFailure><A/></KeepRunningUntilFailure>",
                      R"({"A": {"returns": ["SUCCESS", "RUNNING", "FAILURE"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"A:start:RUNNING"}},
                      {"FAILURE", {"A:run:FAILURE"}}});
}

TEST(RunOnce, SkipsAfterFirstCompletion) {
  auto run = make_run("<RunOnce><A/></RunOnce>", R"({"A": {"returns": ["RUNNING", "FAILURE"]}})");
  expect_steps(*run,
               {{"RUNNING", {"A:start:RUNNING"}}, {"FAILURE", {"A:run:FAILURE"}}, {"SKIPPED", {}}});
  auto cached = make_run(R"(<RunOnce then_skip="false"><A/></RunOnce>)",
                         R"({"A": {"returns": ["FAILURE", "SUCCESS"]}})");
  expect_steps(*cached, {{"FAILURE", {"A:start:FAILURE"}}, {"FAILURE", {}}});
}

TEST(RunOnce, SkippedChildOfSequenceIsPassedOver) {
  auto run = make_run("<Sequence><RunOnce><A/></RunOnce><B/></Sequence>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}},
                      {"SUCCESS", {"B:start:SUCCESS"}}});
}

TEST(Timeout, HaltsChildAtDeadlineOfInjectedTime) {
  auto run =
      make_run(R"(<Timeout msec="500"><A/></Timeout>)", R"({"A": {"returns": ["RUNNING"]}})");
  auto& clock = run->tree().clock();
  clock.set_time(10.0);
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}}});
  clock.set_time(10.4);
  expect_steps(*run, {{"RUNNING", {"A:run:RUNNING"}}});
  clock.set_time(10.5);
  expect_steps(*run, {{"FAILURE", {"A:halt"}}});
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}}});  // restarts the timer at 10.5
  clock.set_time(10.9);
  expect_steps(*run, {{"RUNNING", {"A:run:RUNNING"}}});
}

TEST(Timeout, ChildFinishingInTimeReturnsItsStatus) {
  auto run = make_run(R"(<Timeout msec="100"><A/></Timeout>)",
                      R"({"A": {"returns": ["RUNNING", "SUCCESS"]}})");
  run->tree().clock().set_time(0.0);
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}}});
  run->tree().clock().set_time(0.05);
  expect_steps(*run, {{"SUCCESS", {"A:run:SUCCESS"}}});
}

TEST(Delay, WaitsThenTicksChild) {
  auto run =
      make_run(R"(<Delay delay_msec="200"><A/></Delay>)", R"({"A": {"returns": ["SUCCESS"]}})");
  auto& clock = run->tree().clock();
  clock.set_time(1.0);
  expect_steps(*run, {{"RUNNING", {}}});
  clock.set_time(1.1);
  expect_steps(*run, {{"RUNNING", {}}});
  clock.set_time(1.2);
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}}});
  expect_steps(*run, {{"RUNNING", {}}});  // a new delay starts at 1.2
}

TEST(Delay, ZeroDelayTicksChildImmediately) {
  auto run =
      make_run(R"(<Delay delay_msec="0"><A/></Delay>)", R"({"A": {"returns": ["FAILURE"]}})");
  expect_steps(*run, {{"FAILURE", {"A:start:FAILURE"}}});
}

TEST(Clock, SourceFunctionIsUsed) {
  double t = 0.0;
  auto run =
      make_run(R"(<Timeout msec="1000"><A/></Timeout>)", R"({"A": {"returns": ["RUNNING"]}})");
  run->tree().clock().set_source([&t] { return t; });
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}}});
  t = 2.0;
  expect_steps(*run, {{"FAILURE", {"A:halt"}}});
}
