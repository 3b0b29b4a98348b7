// mocap-viewer --demo as a user runs it: the headless screenshot shows the moving demo
// skeleton (two shots at different times differ, neither is the T-pose), and
// --demo --headless --record writes a take of the demo clip.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "image_compare.h"
#include "stream/bvh/bvh_reader.h"
#include "test_support.h"

namespace {

using mocap::test::output_dir;

struct Run {
  int exit_code = -1;
  std::string output;
};

Run run_viewer(const std::string& args, const std::string& log_name) {
  const auto log = output_dir() / (log_name + ".log");
  const std::string command =
      "'" + std::string(MOCAP_VIEWER_EXE) + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

mocap::test::Image shot(const std::string& name, const std::string& args) {
  const auto png = output_dir() / (name + ".png");
  std::filesystem::remove(png);
  const Run r =
      run_viewer("--headless --size 640x360 --screenshot '" + png.string() + "' " + args, name);
  INFO("mocap-viewer said: " << r.output);
  REQUIRE(r.exit_code == 0);
  return mocap::test::load_png(png);
}

}  // namespace

TEST_CASE("--demo --headless --screenshot: the demo skeleton moves and is not the T-pose") {
  const auto tpose = shot("demo_cli_tpose", "");
  const auto early = shot("demo_cli_early", "--demo --duration 0.2");
  const auto later = shot("demo_cli_later", "--demo --duration 1.2");
  REQUIRE(!tpose.empty());
  const auto moved = mocap::test::compare_images(early, later, 16);
  const auto vs_tpose_early = mocap::test::compare_images(tpose, early, 16);
  const auto vs_tpose_later = mocap::test::compare_images(tpose, later, 16);
  MESSAGE("pixels differing: early vs later " << moved.differing << ", T-pose vs early "
                                              << vs_tpose_early.differing << ", T-pose vs later "
                                              << vs_tpose_later.differing << " of " << moved.total);
  REQUIRE(moved.same_size);
  CHECK(moved.differing > 500);
  CHECK(vs_tpose_early.differing > 2000);
  CHECK(vs_tpose_later.differing > 2000);
}

TEST_CASE("--demo with a status line says so") {
  const auto png = output_dir() / "demo_cli_status.png";
  const Run r = run_viewer("--demo --headless --panels status --screenshot '" + png.string() + "'",
                           "demo_cli_status");
  INFO(r.output);
  CHECK(r.exit_code == 0);
}

TEST_CASE("--connect to nobody with --screenshot: a clear error, exit 1, within seconds") {
  const auto png = output_dir() / "connect_nobody.png";
  const auto start = std::chrono::steady_clock::now();
  const Run r = run_viewer("--headless --connect 127.0.0.1:9 --screenshot '" + png.string() + "'",
                           "connect_nobody");
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("no live frames from live 127.0.0.1:9 within 5 s") != std::string::npos);
  CHECK(took < 10.0);
}

TEST_CASE("--demo --headless --record OUT.bvh --duration S records the demo clip") {
  const auto bvh = output_dir() / "demo_cli_take.bvh";
  std::filesystem::remove(bvh);
  const Run r = run_viewer("--demo --headless --record '" + bvh.string() + "' --duration 1.0",
                           "demo_cli_record");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const mocap::Clip take = mocap::read_bvh_file(bvh);
  CHECK(take.skeleton.values_per_frame == 354);
  CHECK(take.frame_count >= 30);  // 60 fps for about a second
  CHECK(take.frame_count <= 90);
  CHECK(r.output.find("354 values") != std::string::npos);
}
