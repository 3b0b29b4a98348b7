// The BVH reader's HIERARCHY section: an iterative parser (no recursion, so nesting depth
// cannot overflow the stack) that fills a Skeleton. Internal to stream/bvh/.
#pragma once
#include <cstddef>
#include <vector>

#include "stream/bvh/bvh_lexer.h"
#include "stream/model/skeleton.h"

namespace mocap::bvh_detail {

class HierarchyParser {
 public:
  HierarchyParser(Lexer& lex, Skeleton& skeleton) : lex_(lex), skeleton_(skeleton) {}
  // Reads "HIERARCHY", the ROOT blocks and the MOTION keyword, which it returns.
  Token parse();

 private:
  // A joint's bookkeeping while its block is open.
  struct OpenBlock {
    int joint = -1;  // for an End Site: the parent joint
    bool end_site = false;
    bool has_offset = false;
    bool has_channels = false;
    bool has_children = false;
    std::size_t end_site_index = 0;
    Token open;  // the keyword that started the block, for "not closed" messages
  };

  std::string block_name(const OpenBlock& b) const;
  int open_joint(const Token& keyword, int parent);
  void parse_offset(glm::vec3& offset);
  void parse_channels(const Token& keyword, Joint& joint);
  void parse_root(const Token& root_keyword);
  void close_block(const Token& t);
  void end_site_item(const Token& t, OpenBlock& top);
  void offset_or_channels(const Token& t, OpenBlock& top, Joint& joint);
  void open_child(const Token& t, bool is_joint, Joint& joint);

  Lexer& lex_;
  Skeleton& skeleton_;
  std::vector<OpenBlock> open_;
};

}  // namespace mocap::bvh_detail
