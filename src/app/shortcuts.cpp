#include "app/shortcuts.h"

#include <GLFW/glfw3.h>

#include "rig/skinning_methods.h"

namespace app {

namespace {

using session::EditorState;

void play_pause(EditorState* s) {
  s->playback.toggle();
}
void next_frame(EditorState* s) {
  session::step_frames(s, 1);
}
void previous_frame(EditorState* s) {
  session::step_frames(s, -1);
}
void next_key(EditorState* s) {
  session::jump_to_key(s, 1);
}
void previous_key(EditorState* s) {
  session::jump_to_key(s, -1);
}
void first_frame(EditorState* s) {
  if (const rig::Clip* c = s->session.current_clip()) s->playback.set_time(0.0f, c->duration_s);
}
void last_frame(EditorState* s) {
  if (const rig::Clip* c = s->session.current_clip()) s->playback.set_time(c->duration_s, c->duration_s);
}
void toggle_gizmo(EditorState* s) {
  s->show_gizmo = !s->show_gizmo;
}
void frame_selected(EditorState* s) {
  s->frame_selected_requested = true;
}
void frame_model(EditorState* s) {
  s->frame_requested = true;
}
void front_view(EditorState* s) {
  s->camera.view_front();
}
void side_view(EditorState* s) {
  s->camera.view_side();
}
void top_view(EditorState* s) {
  s->camera.view_top();
}
void toggle_authored(EditorState* s) {
  session::toggle_authored(s);
}
void next_skinning_method(EditorState* s) {
  const size_t next = (static_cast<size_t>(s->session.skinning_method()) + 1) % rig::kSkinningMethodCount;
  s->session.set_skinning_method(rig::skinning_methods()[next].id);
}
void toggle_bind_pose(EditorState* s) {
  s->bind_pose = !s->bind_pose;
}
void toggle_help(EditorState* s) {
  s->show_help = !s->show_help;
}
void clear_selection(EditorState* s) {
  session::select_joint(s, -1);
}

const std::array<Shortcut, kShortcutCount> kShortcuts = {{
    {GLFW_KEY_SPACE, -1, 0, false, "Space", "play / pause", play_pause},
    {GLFW_KEY_RIGHT, -1, GLFW_MOD_SHIFT, true, "Shift+Right", "next key of the selected joint", next_key},
    {GLFW_KEY_LEFT, -1, GLFW_MOD_SHIFT, true, "Shift+Left", "previous key of the selected joint", previous_key},
    {GLFW_KEY_UP, -1, 0, true, "Up", "next key of the selected joint", next_key},
    {GLFW_KEY_DOWN, -1, 0, true, "Down", "previous key of the selected joint", previous_key},
    {GLFW_KEY_RIGHT, -1, 0, true, "Right", "one frame forward (pauses)", next_frame},
    {GLFW_KEY_LEFT, -1, 0, true, "Left", "one frame back (pauses)", previous_frame},
    {GLFW_KEY_HOME, -1, 0, false, "Home", "first frame", first_frame},
    {GLFW_KEY_END, -1, 0, false, "End", "last frame", last_frame},
    {GLFW_KEY_F, -1, 0, false, "F", "frame the model", frame_model},
    {GLFW_KEY_PERIOD, GLFW_KEY_KP_DECIMAL, 0, false, ".", "frame the selected joint and what it weights",
     frame_selected},
    {GLFW_KEY_1, GLFW_KEY_KP_1, 0, false, "1", "front view", front_view},
    {GLFW_KEY_3, GLFW_KEY_KP_3, 0, false, "3", "side view", side_view},
    {GLFW_KEY_7, GLFW_KEY_KP_7, 0, false, "7", "top view", top_view},
    {GLFW_KEY_ESCAPE, -1, 0, false, "Escape", "clear the joint selection", clear_selection},
    {GLFW_KEY_R, -1, 0, false, "R", "show or hide the rotation gizmo (drag a ring to pose)", toggle_gizmo},
    {GLFW_KEY_B, -1, 0, false, "B", "show the bind pose or the clip's pose", toggle_bind_pose},
    {GLFW_KEY_A, -1, 0, false, "A", "switch between the authored weights and the last computed scheme",
     toggle_authored},
    {GLFW_KEY_Q, -1, 0, false, "Q", "switch skinning: linear blend / dual quaternion", next_skinning_method},
    {GLFW_KEY_F1, -1, 0, false, "F1", "this help", toggle_help},
}};

}  // namespace

const std::array<Shortcut, kShortcutCount>& shortcuts() {
  return kShortcuts;
}

bool run_shortcut(int key, int mods, bool repeat, session::EditorState* state) {
  for (const Shortcut& s : kShortcuts) {
    if (key != s.key && key != s.alt_key) continue;
    if ((mods & s.mods) != s.mods) continue;
    if (repeat && !s.repeats) return true;  // held down: taken, not run again
    s.run(state);
    return true;
  }
  return false;
}

}  // namespace app
