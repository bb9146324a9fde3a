#include "core/stop_request.h"

#include <gtest/gtest.h>

#include <csignal>

namespace satsim {
namespace {

TEST(StopRequest, RequestAndClear) {
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
  EXPECT_NO_THROW(throw_if_stop_requested());
  request_stop(SIGTERM);
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal(), SIGTERM);
  try {
    throw_if_stop_requested();
    ADD_FAILURE() << "no StopRequested";
  } catch (const StopRequested& s) {
    EXPECT_EQ(s.signal, SIGTERM);
  }
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
}

TEST(StopRequest, ExitCodesAndNames) {
  EXPECT_EQ(stop_exit_code(SIGINT), 130);
  EXPECT_EQ(stop_exit_code(SIGTERM), 143);
  EXPECT_EQ(signal_name(SIGINT), "SIGINT");
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
  EXPECT_EQ(signal_name(SIGHUP), "signal 1");
}

TEST(StopRequest, TheHandlerOnlySetsTheFlagAndResetsItself) {
  clear_stop_request();
  install_stop_handlers();
  ASSERT_EQ(std::raise(SIGINT), 0);  // the process lives on: the handler caught it
  EXPECT_EQ(stop_signal(), SIGINT);
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);  // a second Ctrl-C would end the process at once
  struct sigaction term {};
  sigaction(SIGTERM, nullptr, &term);
  EXPECT_NE(term.sa_handler, SIG_DFL);  // SIGTERM keeps its own handler
  signal(SIGTERM, SIG_DFL);
  clear_stop_request();
}

}  // namespace
}  // namespace satsim
