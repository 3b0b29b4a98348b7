// Skeleton helpers: channel names, lookups, rotation orders.
#include "stream/model/skeleton.h"

#include <algorithm>
#include <cctype>

namespace mocap {
namespace {
constexpr std::string_view kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                              "Xrotation", "Yrotation", "Zrotation"};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}
}  // namespace

std::string_view to_string(Channel c) { return kChannelNames[static_cast<int>(c)]; }

std::optional<Channel> parse_channel(std::string_view text) {
  for (int i = 0; i < 6; ++i)
    if (iequals(text, kChannelNames[i])) return static_cast<Channel>(i);
  return std::nullopt;
}

int Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::add_joint(std::string name, int parent, glm::vec3 offset,
                        std::vector<Channel> channels) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.first_value = values_per_frame;
  values_per_frame += channels.size();
  j.channels = std::move(channels);
  joints.push_back(std::move(j));
  return static_cast<int>(joints.size()) - 1;
}

std::string Skeleton::end_site_name(std::size_t e) const {
  const int parent = end_sites[e].parent;
  std::size_t before = 0;
  for (std::size_t k = 0; k < e; ++k)
    if (end_sites[k].parent == parent) ++before;
  std::string name = joints[static_cast<std::size_t>(parent)].name + ".end";
  if (before > 0) name += std::to_string(before + 1);
  return name;
}

std::optional<EulerOrder> Skeleton::rotation_order(std::size_t joint) const {
  Axis axes[3];
  int n = 0;
  for (Channel c : joints[joint].channels) {
    if (!is_rotation(c)) continue;
    if (n == 3) return std::nullopt;
    axes[n++] = axis_of(c);
  }
  if (n != 3) return std::nullopt;
  return order_of(axes[0], axes[1], axes[2]);
}

std::vector<EulerOrder> Skeleton::rotation_orders() const {
  std::vector<EulerOrder> out;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (auto o = rotation_order(j); o && std::find(out.begin(), out.end(), *o) == out.end())
      out.push_back(*o);
  return out;
}

}  // namespace mocap
