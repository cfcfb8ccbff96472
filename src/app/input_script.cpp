#include "app/input_script.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include <GLFW/glfw3.h>

namespace app {

namespace {

bool parse_button(const std::string& name, int* out) {
  if (name == "left")
    *out = GLFW_MOUSE_BUTTON_LEFT;
  else if (name == "middle")
    *out = GLFW_MOUSE_BUTTON_MIDDLE;
  else if (name == "right")
    *out = GLFW_MOUSE_BUTTON_RIGHT;
  else
    return false;
  return true;
}

// "shift+ctrl+left" into a GLFW key and modifier bits.
bool parse_key(std::string name, int* key, int* mods) {
  *mods = 0;
  for (size_t plus; (plus = name.find('+')) != std::string::npos; name.erase(0, plus + 1)) {
    const std::string mod = name.substr(0, plus);
    if (mod == "shift")
      *mods |= GLFW_MOD_SHIFT;
    else if (mod == "ctrl")
      *mods |= GLFW_MOD_CONTROL;
    else if (mod == "alt")
      *mods |= GLFW_MOD_ALT;
    else
      return false;
  }
  static const struct {
    const char* name;
    int key;
  } kNamed[] = {{"space", GLFW_KEY_SPACE}, {"left", GLFW_KEY_LEFT},     {"right", GLFW_KEY_RIGHT},
                {"up", GLFW_KEY_UP},       {"down", GLFW_KEY_DOWN},     {"home", GLFW_KEY_HOME},
                {"end", GLFW_KEY_END},     {"escape", GLFW_KEY_ESCAPE}, {"enter", GLFW_KEY_ENTER},
                {"tab", GLFW_KEY_TAB},     {"period", GLFW_KEY_PERIOD}};
  for (const auto& k : kNamed) {
    if (name == k.name) {
      *key = k.key;
      return true;
    }
  }
  if (name.size() == 1 && std::isalnum(static_cast<unsigned char>(name[0]))) {
    *key = std::toupper(static_cast<unsigned char>(name[0]));  // GLFW's codes are ASCII here
    return true;
  }
  if (name.size() >= 2 && name[0] == 'f' && std::all_of(name.begin() + 1, name.end(), ::isdigit)) {
    const int n = std::stoi(name.substr(1, 3));
    if (n >= 1 && n <= 12) {
      *key = GLFW_KEY_F1 + n - 1;
      return true;
    }
  }
  return false;
}

// One line into zero (blank or comment), one or two steps; "" or what is wrong.
std::string parse_line(const std::string& line, std::vector<ScriptStep>* out) {
  std::istringstream in(line.substr(0, line.find('#')));
  long frame = 0;
  std::string op;
  if (!(in >> frame)) return in.eof() ? "" : "expected a frame number";
  if (frame < 1 || frame > 100000000) return "the frame must be 1 or more";
  if (!(in >> op)) return "expected a step after the frame";
  ScriptStep step;
  step.frame = static_cast<int>(frame);
  InputEvent& e = step.event;
  std::string word;
  if (op == "move") {
    e.kind = InputEvent::Kind::kCursor;
    if (!(in >> e.x >> e.y)) return "move needs X Y";
  } else if (op == "press" || op == "release" || op == "click") {
    e.kind = InputEvent::Kind::kButton;
    if (!(in >> word) || !parse_button(word, &e.code)) return op + " needs left, middle or right";
    e.action = op == "release" ? GLFW_RELEASE : GLFW_PRESS;
  } else if (op == "key") {
    e.kind = InputEvent::Kind::kKey;
    if (!(in >> word) || !parse_key(word, &e.code, &e.mods)) return "unknown key '" + word + "'";
    e.action = GLFW_PRESS;
  } else if (op == "scroll") {
    e.kind = InputEvent::Kind::kScroll;
    if (!(in >> e.y)) return "scroll needs DY";
  } else if (op == "resize") {
    step.op = ScriptStep::Op::kResize;
    if (!(in >> step.width >> step.height) || step.width < 64 || step.height < 64 || step.width > 16384 ||
        step.height > 16384)
      return "resize needs W H, each 64 to 16384";
  } else {
    return "unknown step '" + op + "'";
  }
  if (in >> word) return "unexpected '" + word + "'";
  out->push_back(step);
  if (op == "click" || op == "key") {  // the release in the same frame
    step.event.action = GLFW_RELEASE;
    out->push_back(step);
  }
  return "";
}

}  // namespace

std::string parse_input_script(const std::string& text, std::vector<ScriptStep>* out) {
  out->clear();
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const std::string error = parse_line(line, out); !error.empty()) {
      out->clear();
      return "line " + std::to_string(n) + ": " + error;
    }
  }
  std::stable_sort(out->begin(), out->end(),
                   [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
  return "";
}

}  // namespace app
