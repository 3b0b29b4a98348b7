// The in-process demo sender: the embedded clip on a free loopback port.
#include "app/session/demo_source.h"

#include <stdexcept>

#include "assets/embedded_assets.h"
#include "stream/bvh/bvh_reader.h"

namespace mocap::app {

Clip demo_clip() {
  const std::string_view text = assets::source("demo.bvh");
  if (text.empty()) throw std::runtime_error("the demo clip (assets/demo.bvh) is not embedded");
  return read_bvh(text, "demo.bvh");
}

std::unique_ptr<StreamServer> start_demo_server(int avatars) {
  ServerOptions options;
  options.bind = "127.0.0.1";
  options.port = 0;
  options.loop = true;  // rate_hz 0: the clip's own rate
  options.avatars = avatars < 1 ? 1 : avatars;
  options.avatar_name = "Demo";  // Demo, or Demo00, Demo01, ... for several
  auto server = std::make_unique<StreamServer>(demo_clip(), options);
  server->start();
  return server;
}

}  // namespace mocap::app
