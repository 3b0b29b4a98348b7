// The project's own demo motion: a procedural, seamlessly looping Neuron clip (relaxed
// walk in place, breathing, head looking around, arm swing and a wave, every finger
// curling in a wave with thumb opposition). `mocap-viewer --demo` streams it;
// app/programs/make_demo_clip.cpp writes it to assets/demo.bvh.
#pragma once
#include "stream/model/neuron_skeleton.h"
#include "stream/model/skeleton.h"

namespace mocap {

// The default layout of the demo: Axis Neuron names, displacement (354 values), YXZ.
inline constexpr StreamLayout kDemoLayout{NeuronVariant::AxisNeuron, true, false, EulerOrder::YXZ};

// `seconds` of motion sampled at `fps`; frame k is at time k / fps, and the motion is
// periodic in `seconds`, so the frame after the last one would be frame 0 again. Values
// are rounded to 4 decimals (what the BVH file stores). Any Neuron layout can be asked for.
Clip make_demo_clip(double seconds = 10.0, double fps = 60.0,
                    const StreamLayout& layout = kDemoLayout);

}  // namespace mocap
