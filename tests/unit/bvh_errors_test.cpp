// Malformed BVH text: every case must give a BvhError naming the line, column and what was
// expected. Also the syntax variants real writers produce, and recover mode.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"

using namespace mocap;

namespace {

// A small valid file; cases edit it line by line (1-based line numbers as in messages).
//  1 HIERARCHY            8   OFFSET 0 10 0              15 }
//  2 ROOT Hips            9   CHANNELS 3 Z.. X.. Y..     16 MOTION
//  3 {                   10   End Site                   17 Frames: 2
//  4  OFFSET 0 0 0       11   {                          18 Frame Time: 0.033333
//  5  CHANNELS 6 ...     12    OFFSET 0 5 0              19 1 2 3 4 5 6 7 8 9
//  6  JOINT Chest        13   }                          20 1 2 3 4 5 6 7 8 9
//  7  {                  14  }
const std::vector<std::string> kBase = {
    "HIERARCHY",
    "ROOT Hips",
    "{",
    "\tOFFSET 0 0 0",
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
    "\tJOINT Chest",
    "\t{",
    "\t\tOFFSET 0 10 0",
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation",
    "\t\tEnd Site",
    "\t\t{",
    "\t\t\tOFFSET 0 5 0",
    "\t\t}",
    "\t}",
    "}",
    "MOTION",
    "Frames: 2",
    "Frame Time: 0.033333",
    "1 2 3 4 5 6 7 8 9",
    "1 2 3 4 5 6 7 8 9",
};

struct Edit {
  enum Kind { Replace, Insert, Erase } kind;
  std::size_t line;  // 1-based; Insert puts the text before this line
  std::string text;
};

std::string build(std::vector<Edit> edits) {
  std::vector<std::string> lines = kBase;
  // Apply from the bottom up so that line numbers refer to the base file.
  std::stable_sort(edits.begin(), edits.end(),
                   [](const Edit& a, const Edit& b) { return a.line > b.line; });
  for (const Edit& e : edits) {
    const auto at = lines.begin() + static_cast<std::ptrdiff_t>(e.line - 1);
    if (e.kind == Edit::Replace) *at = e.text;
    if (e.kind == Edit::Insert) lines.insert(at, e.text);
    if (e.kind == Edit::Erase) lines.erase(at);
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}
Edit replace(std::size_t line, std::string text) {
  return {Edit::Replace, line, std::move(text)};
}
Edit insert(std::size_t line, std::string text) {
  return {Edit::Insert, line, std::move(text)};
}
Edit erase(std::size_t line) {
  return {Edit::Erase, line, {}};
}

struct Case {
  const char* name;
  std::string text;
  std::size_t line, column;
  const char* message;  // must occur in BvhError::message
};

const std::string kWide = "1.25 2.25 3.25 4.25 5.25 6.25 7.25 8.25 9.25";
std::string without_final_newline(std::string s) {
  s.pop_back();
  return s;
}

std::string deep_nesting(int levels) {
  std::string s = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < levels; ++i)
    s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  return s;
}

std::vector<Case> cases() {
  const std::string head = build({}).substr(0, build({}).find("MOTION"));
  return {
      {"empty file", "", 1, 1, "expected HIERARCHY, found end of file"},
      {"misspelt HIERARCHY", build({replace(1, "HIERARCH")}), 1, 1,
       "expected HIERARCHY, found 'HIERARCH'"},
      {"binary junk", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11), 1, 1,
       "expected HIERARCHY, found '\\x89PNG'"},
      {"UTF-16", std::string("\xFF\xFEH\0I\0", 6), 1, 1,
       "the file is UTF-16 text; a BVH file is ASCII (or UTF-8)"},
      {"only HIERARCHY", "HIERARCHY\n", 2, 1, "unexpected end of file: expected ROOT"},
      {"no ROOT", "HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 1\n", 2, 1,
       "HIERARCHY has no ROOT before MOTION"},
      {"ROOT without a name", "HIERARCHY\nROOT\n{\n", 2, 5, "expected a joint name after ROOT"},
      {"missing '{'", "HIERARCHY\nROOT Hips\nOFFSET 0 0 0\n", 3, 1,
       "expected '{' after ROOT Hips, found 'OFFSET'"},
      {"unclosed ROOT at end of file",
       build({erase(20), erase(19), erase(18), erase(17), erase(16), erase(15)}), 15, 1,
       "unexpected end of file: joint 'Hips' (line 2) is not closed (missing '}')"},
      {"unbalanced '}'", build({insert(16, "}")}), 16, 1, "unbalanced '}': no joint is open"},
      {"unknown channel", build({replace(9, "\t\tCHANNELS 3 Zrotation Wrotation Yrotation")}), 9,
       24, "unknown channel 'Wrotation'"},
      {"channel count 7", build({replace(9, "\t\tCHANNELS 7 Zrotation Xrotation Yrotation")}), 9,
       12, "CHANNELS count 7 is out of range (0 to 6)"},
      {"absurd channel count",
       build({replace(9, "\t\tCHANNELS 99999999999999999999999 Zrotation")}), 9, 12,
       "is out of range (0 to 6)"},
      {"fewer channel names than the count",
       build({replace(9, "\t\tCHANNELS 6 Zrotation Xrotation Yrotation")}), 9, 13,
       "CHANNELS 6 lists only 3 channel names"},
      {"more channel names than the count",
       build({replace(9, "\t\tCHANNELS 2 Zrotation Xrotation Yrotation")}), 9, 34,
       "more channel names than CHANNELS 2 declares"},
      {"duplicate channel", build({replace(9, "\t\tCHANNELS 3 Zrotation Xrotation Zrotation")}), 9,
       34, "duplicate channel 'Zrotation' in joint 'Chest'"},
      {"channel count not a number",
       build({replace(9, "\t\tCHANNELS abc Zrotation Xrotation Yrotation")}), 9, 12,
       "expected a channel count after CHANNELS, found 'abc'"},
      {"OFFSET not a number", build({replace(8, "\t\tOFFSET 0 x 0")}), 8, 12,
       "expected OFFSET y, found 'x'"},
      {"OFFSET NaN", build({replace(8, "\t\tOFFSET 0 nan 0")}), 8, 12,
       "OFFSET y 'nan' is not a finite float"},
      {"OFFSET with two values", build({replace(8, "\t\tOFFSET 0 10")}), 9, 3,
       "expected OFFSET z, found 'CHANNELS'"},
      {"second OFFSET", build({insert(10, "\t\tOFFSET 1 1 1")}), 10, 3,
       "second OFFSET in joint 'Chest'"},
      {"joint without OFFSET", build({erase(8)}), 9, 3, "joint 'Chest' has no OFFSET before End"},
      {"joint without CHANNELS", build({erase(9)}), 9, 3,
       "joint 'Chest' has no CHANNELS before End"},
      {"joint closed without CHANNELS",
       build({erase(13), erase(12), erase(11), erase(10), erase(9)}), 9, 2,
       "joint 'Chest' has no CHANNELS"},
      {"CHANNELS in an End Site", build({insert(13, "\t\t\tCHANNELS 1 Xrotation")}), 13, 4,
       "expected '}' in the End Site of joint 'Chest', found 'CHANNELS'"},
      {"End Sight", build({replace(10, "\t\tEnd Sight")}), 10, 7,
       "expected 'Site' after End, found 'Sight'"},
      {"End Site without OFFSET", build({erase(12)}), 12, 3,
       "End Site of joint 'Chest' has no OFFSET"},
      {"unknown keyword in a joint", build({insert(10, "\t\tROTATION 1 2 3")}), 10, 3,
       "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'Chest', found 'ROTATION'"},
      {"MOTION inside a joint", build({erase(15), erase(14)}), 14, 1,
       "unexpected MOTION: joint 'Chest' (line 6) is not closed (missing '}')"},
      {"ROOT inside a joint", build({insert(10, "\t\tROOT Other")}), 10, 3,
       "unexpected ROOT: joint 'Chest' (line 6) is not closed"},
      {"CHANNELS after a child", build({insert(15, "\tCHANNELS 1 Xrotation")}), 15, 2,
       "CHANNELS of joint 'Hips' after its first child"},
      {"JOINT at the top level", build({replace(2, "JOINT Hips")}), 2, 1,
       "expected ROOT, found 'JOINT'"},
      {"end of file after CHANNELS", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS", 5, 9,
       "expected a channel count after CHANNELS, found end of file"},
      {"end of file inside OFFSET", "HIERARCHY\nROOT a\n{\nOFFSET 0 0", 4, 11,
       "unexpected end of file: expected OFFSET z"},
      {"missing Frames:", build({erase(17)}), 17, 1,
       "expected 'Frames:' after MOTION, found 'Frame'"},
      {"negative frame count", build({replace(17, "Frames: -3")}), 17, 9,
       "expected a whole number of frames after 'Frames:', found '-3'"},
      {"fractional frame count", build({replace(17, "Frames: 1.5")}), 17, 9,
       "expected a whole number of frames after 'Frames:', found '1.5'"},
      {"absurd frame count", build({replace(17, "Frames: 99999999999999999999999")}), 17, 9,
       "frame count '99999999999999999999999' is absurdly large"},
      {"more frames declared than bytes", build({replace(17, "Frames: 1000000")}), 17, 9,
       "declares more frames than the remaining 36 bytes can hold (at most 2 frames of 9 values)"},
      {"end of file after Frames:", head + "MOTION\nFrames:", 17, 8,
       "unexpected end of file: expected the frame count"},
      {"missing Frame Time", build({erase(18)}), 18, 1, "expected 'Frame Time:', found '1'"},
      {"Frame Time not a number", build({replace(18, "Frame Time: abc")}), 18, 13,
       "expected a number of seconds after 'Frame Time:', found 'abc'"},
      {"negative Frame Time", build({replace(18, "Frame Time: -0.1")}), 18, 13,
       "frame time '-0.1' is not a finite number >= 0"},
      {"infinite Frame Time", build({replace(18, "Frame Time: inf")}), 18, 13,
       "frame time 'inf' is not a finite number >= 0"},
      {"text after the frame time", build({replace(18, "Frame Time: 0.033333 xyz")}), 18, 22,
       "unexpected 'xyz' after the frame time"},
      {"frame with too few values", build({replace(19, "1 2 3")}), 19, 6,
       "frame 1 has 3 values, expected 9 (a frame is one line)"},
      {"frame with too few values, CRLF", build({replace(19, "1 2 3\r")}), 19, 6,
       "frame 1 has 3 values, expected 9"},
      {"frame with too many values", build({replace(19, "1 2 3 4 5 6 7 8 9 10")}), 19, 19,
       "frame 1: more than 9 values"},
      {"frame value not a number", build({replace(20, "1 2 abc 4 5 6 7 8 9")}), 20, 5,
       "frame 2: expected a number, found 'abc'"},
      {"glued values", build({replace(19, "1 2 3-4 5 6 7 8 9")}), 19, 5,
       "frame 1: expected a number, found '3-4'"},
      {"double sign", build({replace(19, "1 2 +-3 4 5 6 7 8 9")}), 19, 5,
       "frame 1: expected a number, found '+-3'"},
      {"NaN in a frame", build({replace(19, "1 2 nan 4 5 6 7 8 9")}), 19, 5,
       "frame 1: value 'nan' is not a finite float"},
      {"float overflow in a frame", build({replace(19, "1 2 3 4 5 6 7 8 1e39")}), 19, 17,
       "frame 1: value '1e39' is not a finite float"},
      {"fewer frames than declared",
       build({replace(17, "Frames: 3"), replace(19, kWide), replace(20, kWide)}), 21, 1,
       "the file ends after 2 of 3 declared frames"},
      {"fewer frames, no final newline",
       without_final_newline(
           build({replace(17, "Frames: 3"), replace(19, kWide), replace(20, kWide)})),
       20, 45, "the file ends after 2 of 3 declared frames"},
      {"more frames than declared", build({replace(17, "Frames: 1")}), 20, 1,
       "more frames than the 1 declared by 'Frames:'"},
      {"no channels at all",
       build({replace(5, "\tCHANNELS 0"), replace(9, "\t\tCHANNELS 0"), replace(19, ""),
              replace(20, "")}),
       16, 1, "the hierarchy declares no channels"},
      {"300 levels of nesting", deep_nesting(300), 2 + 4 * 256, 1,
       "nesting deeper than 256 levels"},
      {"joint name too long", "HIERARCHY\nROOT " + std::string(2000, 'a') + "\n{\n", 2, 6,
       "joint name longer than 1024 bytes"},
      {"control byte in a name", build({replace(2, "ROOT Hi\x01ps")}), 2, 8,
       "control byte '\\x01' in joint name"},
  };
}

}  // namespace

TEST_CASE("malformed BVH text gives file:line:column and what was expected") {
  const auto all = cases();
  CHECK(all.size() >= 30);
  for (const Case& c : all) {
    CAPTURE(c.name);
    bool threw = false;
    try {
      read_bvh(c.text, "bad.bvh");
    } catch (const BvhError& e) {
      threw = true;
      CHECK(e.file == "bad.bvh");
      CHECK(e.line == c.line);
      CHECK(e.column == c.column);
      CAPTURE(e.message);
      CHECK(e.message.find(c.message) != std::string::npos);
      const std::string where =
          "bad.bvh:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
      CHECK(std::string(e.what()).starts_with(where));
    }
    CHECK(threw);
  }
}

TEST_CASE("the base of the malformed cases is itself valid") {
  const Clip clip = read_bvh(build({}));
  CHECK(clip.frame_count == 2);
  CHECK(clip.skeleton.values_per_frame == 9);
  CHECK(clip.frame(1)[8] == 9.0f);
}

TEST_CASE("10 000 levels of nesting give a clean error, not a stack overflow") {
  CHECK_THROWS_WITH_AS(read_bvh(deep_nesting(10000), "deep.bvh"),
                       "deep.bvh:1026:1: nesting deeper than 256 levels", BvhError);
}

TEST_CASE("syntax variants real writers produce") {
  SUBCASE("case-insensitive keywords, CRLF, tabs, blank lines, no final newline") {
    const std::string text =
        "hierarchy\r\n\r\nroot\tHips\r\n{\r\n\toffset\t0\t0\t0\r\n\tchannels 3 xposition "
        "YPOSITION Zposition\r\n\tend site\r\n\t{\r\n\t\tOffset 1 2 3\r\n\t}\r\n}\r\nmotion\r\n\r\n"
        "frames:\t2\r\nframe time:\t0.5\r\n\r\n1.5e1 -2E-1 +3\r\n\r\n4 5 6";
    const Clip clip = read_bvh(text);
    CHECK(clip.skeleton.joints.size() == 1);
    CHECK(clip.skeleton.joints[0].channels ==
          std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition});
    CHECK(clip.skeleton.end_sites[0].offset.z == 3.0f);
    CHECK(clip.frame_count == 2);
    CHECK(clip.frame_time == 0.5);
    CHECK(clip.values == std::vector<float>{15.0f, -0.2f, 3.0f, 4.0f, 5.0f, 6.0f});
  }
  SUBCASE("names with punctuation and spaces, brace on the name line, several ROOTs") {
    const std::string text =
        "HIERARCHY\nROOT mixamorig:Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Yrotation\n"
        "JOINT  Left Upper Arm (1) {\nCHANNELS 1 Xrotation\nOFFSET 1 0 0\n}\n}\n"
        "ROOT Prop.001\n{\nOFFSET 5 0 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n"
        "MOTION\nFrames:1\nFrame Time:0.01\n10 20\n";
    const Clip clip = read_bvh(text);
    REQUIRE(clip.skeleton.joints.size() == 3);
    CHECK(clip.skeleton.joints[0].name == "mixamorig:Hips");
    CHECK(clip.skeleton.joints[1].name == "Left Upper Arm (1)");
    CHECK(clip.skeleton.joints[1].parent == 0);
    CHECK(clip.skeleton.joints[1].offset.x == 1.0f);
    CHECK(clip.skeleton.joints[2].name == "Prop.001");
    CHECK(clip.skeleton.joints[2].parent == -1);
    CHECK(clip.skeleton.end_sites[0].parent == 2);
    CHECK(clip.frame_time == 0.01);
    CHECK(clip.values == std::vector<float>{10.0f, 20.0f});
  }
  SUBCASE("a patched frame count with padding or leading zeros, and zero frames") {
    for (const char* frames : {"Frames: 2        ", "Frames: 0000000002", "Frames:\t2\t"}) {
      CAPTURE(frames);
      CHECK(read_bvh(build({replace(17, frames)})).frame_count == 2);
    }
    const std::string none = build({replace(17, "Frames: 0"), erase(19), erase(20)});
    CHECK(read_bvh(none).frame_count == 0);
  }
  SUBCASE("a named End Site, a brace on its line") {
    const Clip a = read_bvh(build({replace(10, "\t\tEnd Site Chest_end")}));
    const Clip b = read_bvh(build({replace(10, "\t\tEnd Site {"), erase(11)}));
    CHECK(a.skeleton.end_sites.size() == 1);
    CHECK(b.skeleton.end_sites[0].offset.y == 5.0f);
    CHECK_THROWS_WITH_AS(read_bvh(build({erase(11)}), "x.bvh"),
                         "x.bvh:11:4: expected '{' after End Site, found 'OFFSET'", BvhError);
  }
  SUBCASE("a UTF-8 byte order mark") {
    CHECK(read_bvh("\xEF\xBB\xBF" + build({})).frame_count == 2);
    CHECK_THROWS_WITH_AS(read_bvh("\xEF\xBB\xBFHIERARCHY\nROOT\n", "bom.bvh"),
                         "bom.bvh:2:5: expected a joint name after ROOT", BvhError);
  }
  SUBCASE("denormal and tiny values are numbers, not errors") {
    const Clip clip = read_bvh(build({replace(19, "1e-50 1e-40 3 4 5 6 7 8 9")}));
    CHECK(clip.values[0] == 0.0f);
    CHECK(clip.values[1] > 0.0f);
  }
}

TEST_CASE("recover mode keeps every complete frame of a file cut short") {
  BvhReadOptions recover;
  recover.recover = true;
  const std::string full = build({replace(17, "Frames: 2")});
  SUBCASE("cut inside the second frame") {
    const std::string cut = full.substr(0, full.size() - 6);  // "1 2 3 4 5 6" of frame 2
    CHECK_THROWS_WITH_AS(read_bvh(cut, "cut.bvh"),
                         "cut.bvh:20:12: frame 2 has 6 values, expected 9 (a frame is one line)",
                         BvhError);
    const Clip clip = read_bvh(cut, "cut.bvh", recover);
    CHECK(clip.frame_count == 1);
    CHECK(clip.values.size() == 9);
    REQUIRE(clip.warnings.size() == 2);
    CHECK(clip.warnings[0] == "dropped a partial last line 20 (6 of 9 values)");
    CHECK(clip.warnings[1] == "the file ends after 1 of 2 declared frames");
  }
  SUBCASE("cut inside a number") {
    const std::string cut = build({replace(20, "1 2 3 4 5 6 7 8 9e")}).substr(0, full.size());
    const Clip clip = read_bvh(cut, "cut.bvh", recover);
    CHECK(clip.frame_count == 1);
    CHECK(clip.warnings.at(0).find("ends inside a value") != std::string::npos);
  }
  SUBCASE("a stale count lower than the lines written (the recorder patches once a second)") {
    const std::string text = build({replace(17, "Frames: 1   "), insert(21, "7 7 7 7 7 7 7 7 7")});
    const Clip clip = read_bvh(text, "rec.bvh", recover);
    CHECK(clip.frame_count == 3);
    CHECK(clip.frame(2)[0] == 7.0f);
    CHECK(clip.warnings ==
          std::vector<std::string>{"kept 2 frames beyond the 1 declared by 'Frames:'"});
  }
  SUBCASE("an unterminated last line: kept within the declared count, dropped beyond it") {
    const std::string no_newline = full.substr(0, full.size() - 1);
    CHECK(read_bvh(no_newline, "x", recover).frame_count == 2);
    CHECK(read_bvh(no_newline, "x", recover).warnings.empty());
    const std::string beyond = build({replace(17, "Frames: 1")}).substr(0, full.size() - 1);
    const Clip clip = read_bvh(beyond, "x", recover);
    CHECK(clip.frame_count == 1);
    CHECK(clip.warnings.size() == 1);
  }
  SUBCASE("a declared count far beyond the bytes: no huge reservation, the frames there") {
    const Clip clip = read_bvh(build({replace(17, "Frames: 4000000000")}), "x", recover);
    CHECK(clip.frame_count == 2);
    CHECK(clip.values.capacity() <= 2 * 9);
  }
  SUBCASE("a bad value inside the motion is still an error") {
    CHECK_THROWS_AS(read_bvh(build({replace(19, "1 2 x 4 5 6 7 8 9")}), "x", recover), BvhError);
  }
}

TEST_CASE("progress is reported and can cancel") {
  std::string text = build({replace(17, "Frames: 200000")});
  text.resize(text.rfind("MOTION"));
  text += "MOTION\nFrames: 200000\nFrame Time: 0.01\n";
  for (int i = 0; i < 200000; ++i) text += "1 2 3 4 5 6 7 8 9\n";
  BvhReadOptions options;
  std::vector<double> seen;
  options.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  CHECK(read_bvh(text, "p", options).frame_count == 200000);
  REQUIRE(seen.size() >= 3);
  CHECK(seen.back() == 1.0);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  options.progress = [](double) { return false; };
  try {
    read_bvh(text, "p", options);
    FAIL("not cancelled");
  } catch (const BvhError& e) {
    CHECK(e.message == "cancelled");
    CHECK(e.line > 19);
  }
}

TEST_CASE("a missing file is a BvhError naming it") {
  CHECK_THROWS_WITH_AS(read_bvh_file("/nonexistent/x.bvh"),
                       "/nonexistent/x.bvh: cannot open: No such file or directory", BvhError);
}
