// The BVH reader's entry points: a text in memory, or a file read whole into memory
// through the platform layer (so a file that shrinks while it is read is an error, not a
// SIGBUS, and a pipe or a device is refused), then the HIERARCHY and MOTION parsers.
#include "stream/bvh/bvh_reader.h"

#include "stream/bvh/bvh_hierarchy.h"
#include "stream/bvh/bvh_lexer.h"
#include "stream/bvh/bvh_motion.h"
#include "stream/platform/file_io.h"

namespace mocap {

BvhError::BvhError(std::string file_, std::size_t line_, std::size_t column_, std::string message_)
    : std::runtime_error(line_ == 0 ? file_ + ": " + message_
                                    : file_ + ":" + std::to_string(line_) + ":" +
                                          std::to_string(column_) + ": " + message_),
      file(std::move(file_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

Clip read_bvh(std::string_view text, std::string_view file_name, const BvhReadOptions& options) {
  bvh_detail::Lexer lex(text, file_name);
  Clip clip;
  const bvh_detail::Token motion = bvh_detail::HierarchyParser(lex, clip.skeleton).parse();
  bvh_detail::MotionParser(lex, options, clip).parse(motion);
  return clip;
}

Clip read_bvh_file(const std::filesystem::path& path, const BvhReadOptions& options) {
  platform::FileBytes bytes;
  std::string error;
  if (!platform::read_whole_file(path, options.max_file_bytes, bytes, error))
    throw BvhError(platform::utf8_string(path), 0, 0, error);
  return read_bvh(bytes.view(), platform::utf8_string(path), options);
}

}  // namespace mocap
