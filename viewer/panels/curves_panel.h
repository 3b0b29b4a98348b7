#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "stream/analysis/angle_history.h"
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// The curves of the selected bone's rotation angles and of every pinned bone, one plot each
// (the clip, or live history), stacked; the strip scrolls when they do not fit.
class CurvesPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  struct Track {
    int avatar = 0, joint = -1;
    const AngleHistory* history = nullptr;  // live samples
    bool pinned = false;
  };
  void draw_controls(PanelContext& ctx, bool live);
  // Returns the pin checkbox's new state.
  bool draw_track(PanelContext& ctx, const Track& t, float height);
  void draw_trail_choice(PanelContext& ctx, int joint);
  void draw_plot(PanelContext& ctx, const ClipCurves* cc, const AngleHistory* hist, int count,
                 float height);
  // A bone over the clip, extracted the first time it is shown (kept until the clip changes).
  const ClipCurves* clip_curves(const Scene& scene, int joint);
  std::vector<std::pair<int, ClipCurves>> clip_cache_;
  const Clip* curves_clip_ = nullptr;
  std::size_t curves_frames_ = 0;
};

}  // namespace mocap::viewer
