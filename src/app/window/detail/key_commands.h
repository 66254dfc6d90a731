// The viewer's keyboard commands, in one table: the key and modifiers, the
// command it runs, the key's name as the panel's tooltips and hints show it,
// and what it does. The key handler reads it (keyCommand) and so do the
// on-screen hints (keyNames); a key is added or changed only here.
#pragma once

#include <optional>
#include <string>

namespace platefit {

enum class KeyCommand {
    Confirm,     // a CT volume's threshold window opens; else the fracture line being drawn ends
    Cancel,      // a CT volume's threshold window closes, the work left as it was; else Move fragments ends
    RemovePoint, // the fracture line being drawn loses its last point
    FramePlate,  // the current plate fills the view
    CentreOnGap, // the current plate slides until the widest gap under it is at its middle
    ViewAll,     // the whole bone in view
    Export,      // quick export: the path in the Export field, no questions
    SavePlan,
    KeepPlate,
    MirrorPlate, // the current plate becomes its mirror image (L4-left and L4-right)
    Undo,
    Redo,
};

struct KeyBinding {
    int key = 0;       // GLFW_KEY_...
    int required = 0;  // GLFW_MOD_... held
    int forbidden = 0; // GLFW_MOD_... not held (any other modifier may be)
    KeyCommand command = KeyCommand::Confirm;
    const char* name = ""; // as the hints show it; empty: not shown (a second key for the same)
    const char* help = "";
};

// The command of a key pressed with these modifiers; none when it has none.
std::optional<KeyCommand> keyCommand(int key, int mods);

// The names of a command's keys, "Ctrl+Shift+Z or Ctrl+Y".
std::string keyNames(KeyCommand command);

} // namespace platefit
