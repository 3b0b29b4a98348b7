// The in-process demo sender of mocap-viewer --demo: the embedded demo clip
// (assets/demo.bvh) served by a StreamServer on a free loopback port, looping at its rate,
// so the viewer's own StreamClient receives it over real TCP like any live stream.
#pragma once
#include <memory>

#include "stream/model/skeleton.h"
#include "stream/net/stream_server.h"

namespace mocap::app {

// The embedded demo clip (354 values a frame: Axis Neuron names, displacement, YXZ).
Clip demo_clip();

// Starts the demo sender on 127.0.0.1, port 0 (see StreamServer::port()), streaming
// `avatars` avatars (their motion offset in time). Throws std::runtime_error on failure.
std::unique_ptr<StreamServer> start_demo_server(int avatars = 1);

}  // namespace mocap::app
