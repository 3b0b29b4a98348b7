#!/usr/bin/env python3
"""The deliberate defects of tests/mutations/run-mutations.sh, and their applier.

Each defect is (what it breaks, the test labels that can catch it, a list of (file, old text,
new text) edits); every old text must occur exactly once, or the defect "did not apply" (the
code moved: update the edit, do not drop it). The script builds and runs only those labels.
  defects.py list            name, what it breaks and its labels, tab-separated
  defects.py apply NAME DIR  applies NAME to the source tree DIR
"""
import pathlib
import sys

DEFECTS = {
    "offset-plus-position": (
        "position channels are added to the OFFSET instead of replacing it",
        "unit golden",
        [("stream/model/pose.cpp",
          "t[static_cast<int>(axis_of(c))] = v;",
          "t[static_cast<int>(axis_of(c))] += v;")]),
    "euler-extrinsic": (
        "rotation channels compose extrinsically (R = Rz*Rx*Ry for YXZ)",
        "unit golden",
        [("stream/model/euler.h",
          "r = r * rotation_about<Rotation>(axis_of(channels[k]), values[k]);",
          "r = rotation_about<Rotation>(axis_of(channels[k]), values[k]) * r;")]),
    "recorder-drops-a-frame": (
        "the recorder silently drops the 8th frame it is given",
        "net",
        [("stream/net/recorder.cpp",
          "  if (!writer_->append(take->id, line_)) {\n",
          "  static int seen = 0;\n  if (++seen == 8) return;\n"
          "  if (!writer_->append(take->id, line_)) {\n")]),
    "datacount-off-by-one": (
        "the binary header's DataCount is read one short",
        "unit net",
        [("stream/net/frame_decoder_binary.cpp",
          "cur.count = read_u16(h + 6);",
          "cur.count = read_u16(h + 6) - 1u;")]),
    "accept-nan": (
        "NaN and Inf values are accepted (text and binary)",
        "unit",
        [("stream/net/frame_decoder_binary.cpp",
          "exponent_all_ones |= static_cast<std::uint32_t>((bits & 0x7F800000u) == 0x7F800000u);",
          "(void)exponent_all_ones;"),
         ("stream/bvh/motion_line.cpp",
          "if (!std::isfinite(v)) return Status::NonFinite;",
          "")]),
    "swap-hands": (
        "the left and right hand bones swap names",
        "unit golden",
        [("stream/model/neuron_skeleton.cpp",
          '{16, 10, "RightHand", "RH",',
          '{16, 10, "LeftHand", "LH",'),
         ("stream/model/neuron_skeleton.cpp",
          '{39, 14, "LeftHand", "LH",',
          '{39, 14, "RightHand", "RH",')]),
    "sensor-ids-shifted": (
        "every sensor ID is shown one higher",
        "golden",
        [("viewer/scene.cpp",
          "ji.sensor_id = bones[b].sensor_id;",
          "ji.sensor_id = bones[b].sensor_id ? bones[b].sensor_id + 1 : 0;")]),
    "table-units-wrong": (
        "the bone table's positions are divided by 100 in cm and shown raw in m",
        "golden",
        [("viewer/panels/bone_table.cpp",
          "shape.position_factor = av.unit_scale / (metres ? 100.0f : 1.0f);",
          "shape.position_factor = av.unit_scale / (metres ? 1.0f : 100.0f);")]),
    "units-m-shown-for-cm": (
        "the bone table shows metres when centimetres are asked (--units m for cm)",
        "golden",
        [("viewer/panels/bone_table.cpp",
          "const bool metres = settings.units == Units::Metres;",
          "const bool metres = true;")]),
    "finger-2-degrees": (
        "LeftHandIndex2 bends 2 degrees more about Z than its values say",
        "golden",
        [("stream/model/pose.cpp",
          "  glm::mat4 m(r);\n",
          '  if (joint.name == "LeftHandIndex2") r = r * axis_rotation(Axis::Z, 2.0f);\n'
          "  glm::mat4 m(r);\n")]),
    "frame-time-mean-gap": (
        "a take's frame time is its elapsed time over its frame count (bursts and pauses count)",
        "unit net",
        [("stream/analysis/rate_estimator.cpp",
          "  return (closed_cxy_ + stretch_.cxy()) / (closed_cxx_ + stretch_.cxx());",
          "  return static_cast<double>(last_t_ns_ - stretch_.t0) * 1e-9 / static_cast<double>(frames_);")]),
    "take-name-ignores-its-files": (
        "a take's .avatar<k>/.part<n> files do not count as its own (named free, not refused)",
        "unit",
        [("stream/net/recorder.cpp",
          "    if (is_take_suffix(middle)) return (folder / name).string();",
          "    if (is_take_suffix(middle) && false) return (folder / name).string();")]),
    "existing-take-not-refused": (
        "a record name that exists is not refused up front (no message, only the writer's create fails)",
        "unit net",
        [("stream/net/recorder.cpp",
          "    const std::string existing = existing_take_file(path);",
          "    const std::string existing;")]),
    "burst-first-frame-only": (
        "of several frames arriving in one read only the first is decoded, the rest of the read dropped",
        "unit net",
        [("stream/net/frame_decoder.cpp",
          "    if (!whole) return p;  // an unfinished frame begins at p\n  }",
          "    if (!whole) return p;  // an unfinished frame begins at p\n    return n;\n  }")]),
}


def apply(name, root):
    root = pathlib.Path(root)
    _, _, edits = DEFECTS[name]
    for rel, old, new in edits:
        path = root / rel
        text = path.read_text()
        if text.count(old) != 1:
            sys.exit(f"{name}: did not apply: {rel} has {text.count(old)} of {old!r}")
        path.write_text(text.replace(old, new))


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] == "list":
        for k, (what, suites, _) in DEFECTS.items():
            print(f"{k}\t{what}\t{suites}")
    elif len(sys.argv) == 4 and sys.argv[1] == "apply":
        apply(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
