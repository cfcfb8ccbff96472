#pragma once
// One channel's plot in the Joint panel, drawn with ImGui's draw list: the channel's components
// over the clip on a value axis (its minimum and maximum written at the left edge), the current
// time as a line, a marker at each key of the channel in a strip under the curves, and the
// cursor's time while the mouse is over it. It reports what the mouse did; the panel turns that
// into a tooltip and a jump to a key.

#include "session/editor_state.h"
#include "ui/layout.h"

namespace ui {

// What a plot shows. `samples[k]` holds `sample_count` values of component k (x, y, z) evenly
// spaced over [0, duration_s]; `keys` are the channel's key times in seconds. Nothing here is
// copied or kept past the call.
struct ChannelPlot {
  const float* samples[3] = {nullptr, nullptr, nullptr};
  int sample_count = 0;
  session::KeyTimes keys;
  float duration_s = 0.0f;
  float time_s = 0.0f;                  // the clip time drawn as a line
  int key_before = -1, key_after = -1;  // the keys the current sample blends, drawn highlighted
  const char* title = "";               // drawn at the top right, e.g. "R (deg)"
};

// Where a plot was drawn this frame, in window pixels: its rectangle, the x of time 0 and of the
// clip's end, and the y of the key markers' centre. `visible` is false when the plot lay (partly)
// outside the panel's visible area, or was not drawn.
struct PlotGeometry {
  bool visible = false;
  Rect rect;
  float time0_x = 0.0f, time1_x = 0.0f, marker_y = 0.0f;
};

// What the mouse did over a plot this frame: whether it is over it and the clip time under it,
// the key marker under it (index into plot.keys, -1 for none) and the marker clicked (-1: none).
struct PlotEvent {
  bool hovered = false;
  float hovered_time_s = 0.0f;
  int hovered_key = -1;
  int clicked_key = -1;
};

// The time axis of a plot: pixel column `x0` is time 0 and `x1` the clip's end, `duration_s`.
// Returns the x of `time_s`, clamped to the axis (x0 for a clip of no duration or a non-finite
// time).
float time_to_x(float time_s, float x0, float x1, float duration_s);

// The key marker that pixel column `x` hits: the index (into `keys`) of the key whose marker is
// nearest to `x`, if within `reach` pixels, else -1 (also for no keys).
int key_marker_at(const session::KeyTimes& keys, float x, float x0, float x1, float duration_s, float reach);

// Draws `plot` as one item of the current window, as wide as the content region and `height`
// pixels tall (at least 40), identified by `id`; fills `geometry` when non-null. Allocates
// nothing beyond ImGui's own reused buffers.
PlotEvent draw_channel_plot(const char* id, const ChannelPlot& plot, float height, PlotGeometry* geometry);

}  // namespace ui
