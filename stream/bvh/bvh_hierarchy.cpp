// HIERARCHY parsing: ROOT/JOINT/End Site blocks, OFFSET and CHANNELS in either order, with
// a file:line:column error for everything a writer can get wrong.
#include "stream/bvh/bvh_hierarchy.h"

#include <algorithm>
#include <optional>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/motion_line.h"

namespace mocap::bvh_detail {

namespace {

// One number token through the shared motion-line parser (same syntax as motion values).
float parse_float_token(Lexer& lex, const Token& t, std::string_view what) {
  if (t.eof()) lex.fail(t, "unexpected end of file: expected " + std::string(what));
  float v = 0.0f;
  const MotionLineResult r = parse_motion_line(t.text, std::span<float>(&v, 1));
  if (r.status == MotionLineResult::Status::NonFinite)
    lex.fail(t, std::string(what) + " " + quote(t.text) + " is not a finite float");
  // The motion parser takes NUL as a separator; inside a header token it is junk.
  if (!r.ok() || r.count != 1 || t.text.find('\0') != std::string_view::npos)
    lex.fail(t, "expected " + std::string(what) + ", found " + quote(t.text));
  return v;
}

}  // namespace

Token HierarchyParser::parse() {
  const Token first = lex_.next();
  if (first.text.starts_with("\xFF\xFE") || first.text.starts_with("\xFE\xFF"))
    lex_.fail(first, "the file is UTF-16 text; a BVH file is ASCII (or UTF-8)");
  if (!iequals(first.text, "HIERARCHY"))
    lex_.fail(first, "expected HIERARCHY, found " + quote(first.text));
  while (true) {
    const Token t = lex_.next();
    if (iequals(t.text, "ROOT")) {
      parse_root(t);
    } else if (iequals(t.text, "MOTION")) {
      if (skeleton_.joints.empty()) lex_.fail(t, "HIERARCHY has no ROOT before MOTION");
      return t;
    } else if (t.eof()) {
      lex_.fail(t, skeleton_.joints.empty() ? "unexpected end of file: expected ROOT"
                                            : "unexpected end of file: expected ROOT or MOTION");
    } else if (t.text == "}") {
      lex_.fail(t, "unbalanced '}': no joint is open");
    } else {
      lex_.fail(
          t, std::string(skeleton_.joints.empty() ? "expected ROOT" : "expected ROOT or MOTION") +
                 ", found " + quote(t.text));
    }
  }
}

std::string HierarchyParser::block_name(const OpenBlock& b) const {
  const std::string& name = skeleton_.joints[static_cast<std::size_t>(b.joint)].name;
  return b.end_site ? "End Site of joint '" + name + "'" : "joint '" + name + "'";
}

// Reads the name after ROOT/JOINT (the rest of the line, trimmed) and the opening brace,
// which may end that same line. Returns the new joint.
int HierarchyParser::open_joint(const Token& keyword, int parent) {
  std::size_t column = 0;
  std::string_view rest = lex_.rest_of_line(column);
  std::size_t lead = 0;
  while (lead < rest.size() && is_space(rest[lead])) ++lead;
  rest.remove_prefix(lead);
  column += lead;
  while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
  bool brace = false;
  if (!rest.empty() && rest.back() == '{') {
    rest.remove_suffix(1);
    while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    brace = true;
  }
  const std::string kw(keyword.text);
  if (rest.empty()) lex_.fail(keyword.line, column, "expected a joint name after " + kw);
  if (rest.size() > kBvhMaxNameLength)
    lex_.fail(keyword.line, column,
              "joint name longer than " + std::to_string(kBvhMaxNameLength) + " bytes");
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(rest[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      lex_.fail(keyword.line, column + i,
                "control byte " + quote(rest.substr(i, 1)) + " in joint name");
  }
  if (!brace) {
    const Token b = lex_.next();
    if (b.text != "{")
      lex_.fail(b,
                "expected '{' after " + kw + " " + std::string(rest) + ", found " + quote(b.text));
  }
  Joint j;
  j.name = std::string(rest);
  j.parent = parent;
  skeleton_.joints.push_back(std::move(j));
  return static_cast<int>(skeleton_.joints.size()) - 1;
}

void HierarchyParser::parse_offset(glm::vec3& offset) {
  for (int k = 0; k < 3; ++k) {
    static constexpr const char* kWhat[] = {"OFFSET x", "OFFSET y", "OFFSET z"};
    offset[k] = parse_float_token(lex_, lex_.next(), kWhat[k]);
  }
}

void HierarchyParser::parse_channels(const Token& keyword, Joint& joint) {
  const Token count_token = lex_.next();
  std::uint64_t count = 0;
  const WholeNumber parsed = parse_whole_number(count_token.text, count);
  if (parsed == WholeNumber::NotANumber)
    lex_.fail(count_token,
              "expected a channel count after CHANNELS, found " + quote(count_token.text));
  if (parsed == WholeNumber::TooLarge || count > 6)
    lex_.fail(count_token,
              "CHANNELS count " + std::string(count_token.text) + " is out of range (0 to 6)");
  joint.channels.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    const Token t = lex_.peek();
    const std::optional<Channel> c = parse_channel(t.text);
    if (!c) {
      if (t.eof() || t.line != keyword.line)
        lex_.fail(keyword.line, lex_.end_column(count_token),
                  "CHANNELS " + std::to_string(count) + " lists only " + std::to_string(i) +
                      " channel names");
      lex_.fail(t, "unknown channel " + quote(t.text) +
                       " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                       "Zrotation)");
    }
    lex_.next();
    if (std::find(joint.channels.begin(), joint.channels.end(), *c) != joint.channels.end())
      lex_.fail(t, "duplicate channel " + quote(t.text) + " in joint '" + joint.name + "'");
    joint.channels.push_back(*c);
  }
  const Token extra = lex_.peek();
  if (!extra.eof() && extra.line == keyword.line && parse_channel(extra.text))
    lex_.fail(extra, "more channel names than CHANNELS " + std::to_string(count) + " declares");
  joint.first_value = skeleton_.values_per_frame;
  skeleton_.values_per_frame += joint.channels.size();
}

void HierarchyParser::parse_root(const Token& root_keyword) {
  open_.clear();
  OpenBlock root;
  root.joint = open_joint(root_keyword, -1);
  root.open = root_keyword;
  open_.push_back(root);
  while (!open_.empty()) {
    OpenBlock& top = open_.back();
    const Token t = lex_.next();
    if (t.eof())
      lex_.fail(t, "unexpected end of file: " + block_name(top) + " (line " +
                       std::to_string(top.open.line) + ") is not closed (missing '}')");
    if (t.text == "}") {
      close_block(t);
      continue;
    }
    if (top.end_site) {
      end_site_item(t, top);
      continue;
    }
    Joint& joint = skeleton_.joints[static_cast<std::size_t>(top.joint)];
    if (iequals(t.text, "OFFSET") || iequals(t.text, "CHANNELS")) {
      offset_or_channels(t, top, joint);
      continue;
    }
    const bool is_joint = iequals(t.text, "JOINT");
    if (is_joint || iequals(t.text, "End")) {
      open_child(t, is_joint, joint);  // invalidates `top` and `joint`
      continue;
    }
    if (iequals(t.text, "ROOT") || iequals(t.text, "MOTION"))
      lex_.fail(t, "unexpected " + std::string(t.text) + ": " + block_name(top) + " (line " +
                       std::to_string(top.open.line) + ") is not closed (missing '}')");
    lex_.fail(t, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint '" + joint.name +
                     "', found " + quote(t.text));
  }
}

void HierarchyParser::close_block(const Token& t) {
  const OpenBlock& top = open_.back();
  if (!top.has_offset) lex_.fail(t, block_name(top) + " has no OFFSET");
  if (!top.end_site && !top.has_channels) lex_.fail(t, block_name(top) + " has no CHANNELS");
  open_.pop_back();
}

void HierarchyParser::end_site_item(const Token& t, OpenBlock& top) {
  if (!iequals(t.text, "OFFSET") || top.has_offset)
    lex_.fail(t, "expected " + std::string(top.has_offset ? "'}'" : "OFFSET") +
                     " in the End Site of joint '" +
                     skeleton_.joints[static_cast<std::size_t>(top.joint)].name + "', found " +
                     quote(t.text));
  parse_offset(skeleton_.end_sites[top.end_site_index].offset);
  top.has_offset = true;
}

void HierarchyParser::offset_or_channels(const Token& t, OpenBlock& top, Joint& joint) {
  const bool is_offset = iequals(t.text, "OFFSET");
  if (top.has_children)
    lex_.fail(t, std::string(t.text) + " of joint '" + joint.name +
                     "' after its first child (it must come before JOINT and End Site)");
  bool& seen = is_offset ? top.has_offset : top.has_channels;
  if (seen) lex_.fail(t, "second " + std::string(t.text) + " in joint '" + joint.name + "'");
  seen = true;
  if (is_offset) {
    parse_offset(joint.offset);
  } else {
    parse_channels(t, joint);
  }
}

void HierarchyParser::open_child(const Token& t, bool is_joint, Joint& joint) {
  OpenBlock& top = open_.back();
  if (!top.has_offset)
    lex_.fail(t, "joint '" + joint.name + "' has no OFFSET before " + std::string(t.text));
  if (!top.has_channels)
    lex_.fail(t, "joint '" + joint.name + "' has no CHANNELS before " + std::string(t.text));
  if (open_.size() >= kBvhMaxDepth)
    lex_.fail(t, "nesting deeper than " + std::to_string(kBvhMaxDepth) + " levels");
  top.has_children = true;
  OpenBlock child;
  child.open = t;
  if (is_joint) {
    child.joint = open_joint(t, top.joint);
  } else {
    const Token site = lex_.next();
    if (!iequals(site.text, "Site"))
      lex_.fail(site, "expected 'Site' after End, found " + quote(site.text));
    // Some exporters name the End Site ("End Site Head_end"): the rest of the line is
    // ignored, except an opening brace at its end.
    std::size_t rest_column = 0;
    std::string_view rest = lex_.rest_of_line(rest_column);
    while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    if (rest.empty() || rest.back() != '{') {
      const Token b = lex_.next();
      if (b.text != "{") lex_.fail(b, "expected '{' after End Site, found " + quote(b.text));
    }
    child.joint = top.joint;
    child.end_site = true;
    child.end_site_index = skeleton_.end_sites.size();
    skeleton_.end_sites.push_back({top.joint, glm::vec3(0.0f)});
  }
  open_.push_back(child);
}

}  // namespace mocap::bvh_detail
