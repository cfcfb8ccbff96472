#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "rig/euler.h"
#include "rig/sampler.h"
#include "session/editor_state.h"
#include "ui/joint_plot.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

// Text is formatted into stack buffers, never std::string: a frame allocates nothing.
using Text = char[96];

// Where each channel's plot was drawn in the last frame (joint_panel_plot).
std::array<PlotGeometry, rig::kChannelCount> g_plots;

// The label column of a block: wide enough for its longest label, "XYZ deg".
float label_width() {
  return ImGui::CalcTextSize("XYZ deg ").x;
}

// "%.*f" of `v`, without the sign of a value that prints as zero ("-0.000" is 0.000).
void fixed(float v, int decimals, Text out) {
  std::snprintf(out, sizeof(Text), "%.*f", decimals, v);
  if (out[0] != '-') return;
  for (const char* c = out + 1; *c; ++c)
    if (*c != '0' && *c != '.') return;
  std::snprintf(out, sizeof(Text), "%.*f", decimals, 0.0f);
}

// `v` with as many decimals (at most `decimals`) as fit `width` pixels; when none fits, the
// narrower of no decimals and two significant digits (which clips rather than overflow).
void fit_number(float v, int decimals, float width, Text out) {
  for (int d = decimals; d >= 0; --d) {
    fixed(v, d, out);
    if (ImGui::CalcTextSize(out).x <= width) return;
  }
  Text short_form;
  std::snprintf(short_form, sizeof short_form, "%.2g", v);
  if (ImGui::CalcTextSize(short_form).x < ImGui::CalcTextSize(out).x)
    std::snprintf(out, sizeof(Text), "%s", short_form);
}

// One line of a block: `label` in a column `label_w` wide, then `n` numbers (or `n` strings when
// `v` is null) right-aligned in the first `n` of `grid` equal columns that share the rest of the
// content width, so that the line never reaches past the panel's edge.
void columns_row(const char* label, const float* v, const char* const* strings, int n, int grid, int decimals, bool dim,
                 float label_w) {
  const float start = ImGui::GetCursorPosX();
  const float column =
      std::max(1.0f, std::floor((ImGui::GetContentRegionAvail().x - label_w) / static_cast<float>(grid)));
  if (dim) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(label);
  for (int i = 0; i < n; ++i) {
    Text cell;
    if (v) {
      fit_number(v[i], decimals, column - 6.0f, cell);
    } else {
      std::snprintf(cell, sizeof cell, "%s", strings[i]);
    }
    const float w = ImGui::CalcTextSize(cell).x;
    ImGui::SameLine();
    ImGui::SetCursorPosX(start + label_w + column * static_cast<float>(i + 1) - w);
    ImGui::TextUnformatted(cell);
  }
  if (dim) ImGui::PopStyleColor();
}

void number_row(const char* label, const float* v, int n, int decimals = 3, int grid = 0) {
  columns_row(label, v, nullptr, n, grid > 0 ? grid : n, decimals, false, label_width());
}

// The column heads of a block's vectors: x y z, and w for a quaternion.
void heading_row(int n) {
  static const char* const kNames[4] = {"x", "y", "z", "w"};
  columns_row("", nullptr, kNames, n, n, 0, true, label_width());
}

// `label` in the label column, then free text, wrapped inside the value column when the panel is
// narrower than the line.
void text_row(const char* label, const char* text) {
  const float start = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(label);
  ImGui::SameLine();
  ImGui::SetCursorPosX(start + label_width());
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
}

void key_row(const char* label, int index, float time_s) {
  Text text;
  if (index < 0) {
    std::snprintf(text, sizeof text, "-");
  } else {
    std::snprintf(text, sizeof text, "#%d at %.4f s", index, time_s);
  }
  text_row(label, text);
}

constexpr const char* kChannelTitle[rig::kChannelCount] = {"Translation", "Rotation", "Scale"};
constexpr const char* kChannelLetter[rig::kChannelCount] = {"T", "R", "S"};
constexpr const char* kPlotTitle[rig::kChannelCount] = {"T", "R (deg)", "S"};

// One channel's block: its method, the keys around the time with their values, the factors, the
// negation (rotation), the result (rotation: the quaternion and XYZ Euler degrees) and, for a
// channel with keys, its plot. A block's lines depend on the joint and clip only, not on the time,
// so playing never moves the plot under the cursor.
void channel_block(session::EditorState& s, const rig::Clip& clip, int channel, const rig::ChannelProbe& p,
                   float clip_time_s) {
  const rig::Channel ch = static_cast<rig::Channel>(channel);
  const bool rotation = ch == rig::Channel::kRotation;
  const int n = rotation ? 4 : 3;
  const session::KeyTimes keys = session::channel_key_times(s, ch);
  // The title as long as the header has room for: with the key count, without it, or the
  // channel's letter alone (a header's label counts as content however narrow the panel is).
  const float room = ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() - 2.0f * ImGui::GetStyle().FramePadding.x;
  const char* method = rig::to_string(p.method);
  Text title;
  for (int form = 0; form < 3; ++form) {
    if (form == 0 && keys.count > 0) {
      std::snprintf(title, sizeof title, "%s: %s, %d key%s###%s", kChannelTitle[channel], method, keys.count,
                    keys.count == 1 ? "" : "s", kChannelLetter[channel]);
    } else if (form == 0) {
      std::snprintf(title, sizeof title, "%s: %s (no keys)###%s", kChannelTitle[channel], method,
                    kChannelLetter[channel]);
    } else {
      std::snprintf(title, sizeof title, "%s: %s###%s", form == 1 ? kChannelTitle[channel] : kChannelLetter[channel],
                    method, kChannelLetter[channel]);
    }
    if (ImGui::CalcTextSize(title, nullptr, true).x <= room) break;
  }
  if (!ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushID(channel);
  heading_row(n);
  const float* before = &p.value_before.x;
  const float* after = &p.value_after.x;
  if (keys.count > 0) {
    key_row("before", p.key_before, p.time_before_s);
    number_row("", before, n);
    key_row("after", p.key_after, p.time_after_s);
    number_row("", after, n);
    Text factor;
    std::snprintf(factor, sizeof factor, "%.4f used, %.4f raw", p.factor, p.factor_raw);
    text_row("factor", factor);
    if (rotation) text_row("negated", p.negated ? "yes (shorter arc)" : "no");
  }
  number_row("result", &p.result.x, n);
  if (rotation) {
    const glm::vec3 euler = rig::euler_xyz_degrees(glm::quat(p.result.w, p.result.x, p.result.y, p.result.z));
    number_row("XYZ deg", &euler.x, 3, 2, 4);  // under the quaternion's x, y, z
  }
  if (keys.count > 0) {
    const int samples = session::EditorState::kCurveSamples;
    ChannelPlot plot;
    for (int k = 0; k < 3; ++k) plot.samples[k] = s.curves.data() + static_cast<size_t>((channel * 3 + k) * samples);
    plot.sample_count = samples;
    plot.keys = keys;
    plot.duration_s = clip.duration_s;
    plot.time_s = clip_time_s;
    plot.key_before = p.key_before;
    plot.key_after = p.key_after;
    plot.title = kPlotTitle[channel];
    const PlotEvent e = draw_channel_plot("plot", plot, 72.0f, &g_plots[static_cast<size_t>(channel)]);
    if (e.clicked_key >= 0) session::jump_to_channel_key(&s, ch, e.clicked_key);
    if (e.hovered_key >= 0) {
      ImGui::SetTooltip("%s key #%d at %.4f s\nclick: go to this key", kChannelTitle[channel], e.hovered_key,
                        keys.times_s[e.hovered_key]);
    } else if (e.hovered) {
      // The exact value under the cursor, sampled as playback samples it, not the plotted points.
      const rig::JointProbe at = rig::probe_joint(clip, s.session.rig().skeleton, s.selected_joint(), e.hovered_time_s);
      glm::vec3 v = at.local.translation;
      if (rotation) v = rig::euler_xyz_degrees(at.local.rotation);
      if (ch == rig::Channel::kScale) v = at.local.scale;
      ImGui::SetTooltip("%.4f s\nx %.4f\ny %.4f\nz %.4f%s", e.hovered_time_s, v.x, v.y, v.z,
                        rotation ? "\n(XYZ Euler, degrees)" : "");
    }
  }
  ImGui::PopID();
}

void matrix(const char* label, const glm::mat4& m) {
  ImGui::TextWrapped("%s", label);
  for (int r = 0; r < 4; ++r) {
    const float row[4] = {m[0][r], m[1][r], m[2][r], m[3][r]};
    columns_row("", row, nullptr, 4, 4, 4, false, 0.0f);  // the whole width for the four columns
  }
}

}  // namespace

const PlotGeometry& joint_panel_plot(rig::Channel channel) {
  return g_plots[static_cast<size_t>(channel)];
}

void draw_joint_inspector_panel(session::EditorState& s) {
  for (PlotGeometry& g : g_plots) g = PlotGeometry{};
  if (!place_next(Slot::kJoint)) return;
  ImGui::Begin("Joint", nullptr, kPanelFlags);
  const int j = s.selected_joint();
  if (!s.session.loaded() || j < 0) {
    ImGui::TextWrapped("Select a joint in the viewport or the Skeleton panel.");
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  const int parent = r.skeleton.parents[static_cast<size_t>(j)];
  ImGui::TextWrapped("%s (joint %d, parent %s)%s", r.skeleton.names[static_cast<size_t>(j)].c_str(), j,
                     parent < 0 ? "none" : r.skeleton.names[static_cast<size_t>(parent)].c_str(),
                     r.skeleton.is_bone(j) ? "" : ", binds no vertex");
  draw_pose_controls(s);
  const rig::Clip* c = s.session.current_clip();
  if (!c) {
    ImGui::TextWrapped("No clip: the joint keeps its rest transform.");
  } else {
    const float t = rig::clip_time(*c, s.playback.time_s(), s.playback.loop());
    const rig::JointProbe probe = rig::probe_joint(*c, r.skeleton, j, t);
    // The same words as the blocks' titles: what each channel's sample did at this time. In the
    // bind pose the clip's blocks stay where they are, greyed: what the clip would give now.
    ImGui::TextWrapped("T %s, R %s, S %s", rig::to_string(probe.translation.method),
                       rig::to_string(probe.rotation.method), rig::to_string(probe.scale.method));
    if (s.bind_pose && ImGui::IsItemHovered())
      ImGui::SetTooltip("the bind pose is shown: these are the clip's values at this time, not applied");
    if (!probe.animated) ImGui::TextWrapped("Not animated in this clip: its rest transform is used.");
    session::refresh_curves(&s);
    ImGui::BeginDisabled(s.bind_pose);
    for (int channel = 0; channel < rig::kChannelCount; ++channel)
      channel_block(s, *c, channel, probe.channel(static_cast<rig::Channel>(channel)), t);
    ImGui::EndDisabled();
  }
  if (ImGui::CollapsingHeader("Matrices")) {
    matrix("local", s.session.pose().local()[static_cast<size_t>(j)]);
    matrix("model", s.session.pose().model()[static_cast<size_t>(j)]);
    matrix("skinning (model x inverse bind)", s.session.pose().skinning()[static_cast<size_t>(j)]);
  }
  ImGui::End();
}

}  // namespace ui
