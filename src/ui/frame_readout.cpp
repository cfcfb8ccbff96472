#include <cstdio>

#include <imgui.h>

#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_frame_readout(float frame_ms, const char* note) {
  const Rect area = viewport_rect();
  char text[96];
  if (frame_ms > 0.0f) {
    std::snprintf(text, sizeof text, "%.1f ms  %s", frame_ms, note);
  } else {
    std::snprintf(text, sizeof text, "idle  %s", note);
  }
  const ImVec2 size = ImGui::CalcTextSize(text);
  const ImVec2 at(area.x + area.width - size.x - 8.0f, area.y + 6.0f);
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  draw->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                      IM_COL32(0, 0, 0, 140), 3.0f);
  // Green within a 60 Hz frame, amber to 33 ms, red beyond.
  const ImU32 color = frame_ms <= 16.7f   ? IM_COL32(140, 230, 140, 255)
                      : frame_ms <= 33.4f ? IM_COL32(240, 200, 90, 255)
                                          : IM_COL32(250, 110, 100, 255);
  draw->AddText(at, color, text);
}

}  // namespace ui
