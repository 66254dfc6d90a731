// The table of the viewer's keys (see key_commands.h).
#include "app/window/detail/key_commands.h"

#include <array>

#include <GLFW/glfw3.h>

namespace platefit {
namespace {

constexpr int ctrl = GLFW_MOD_CONTROL;
constexpr int shift = GLFW_MOD_SHIFT;

constexpr std::array bindings{
    KeyBinding{GLFW_KEY_ENTER, 0, 0, KeyCommand::Confirm, "Enter",
               "opens a CT volume at the threshold chosen; ends the fracture line being drawn"},
    KeyBinding{GLFW_KEY_KP_ENTER, 0, 0, KeyCommand::Confirm, "", "as Enter"},
    KeyBinding{GLFW_KEY_ESCAPE, 0, 0, KeyCommand::Cancel, "Esc",
               "cancels a CT volume's threshold window: the work stays as it was; leaves Move fragments"},
    KeyBinding{GLFW_KEY_BACKSPACE, 0, ctrl, KeyCommand::RemovePoint, "Backspace",
               "removes the last point of the fracture line being drawn"},
    KeyBinding{GLFW_KEY_F, 0, ctrl, KeyCommand::FramePlate, "F", "the current plate fills the view"},
    KeyBinding{GLFW_KEY_G, 0, ctrl, KeyCommand::CentreOnGap, "G",
               "slides the current plate until the widest gap under it lies between its middle holes"},
    KeyBinding{GLFW_KEY_HOME, 0, ctrl, KeyCommand::ViewAll, "Home", "the whole bone in view"},
    KeyBinding{GLFW_KEY_M, 0, ctrl, KeyCommand::MirrorPlate, "M",
               "the current plate becomes its mirror image: an L plate for the other side"},
    KeyBinding{GLFW_KEY_E, ctrl, 0, KeyCommand::Export, "Ctrl+E",
               "exports the plates to the Export field's path, no questions"},
    KeyBinding{GLFW_KEY_S, ctrl, 0, KeyCommand::SavePlan, "Ctrl+S",
               "saves the plan to the Plan field's path"},
    KeyBinding{GLFW_KEY_K, ctrl, 0, KeyCommand::KeepPlate, "Ctrl+K", "keeps the current plate"},
    KeyBinding{GLFW_KEY_Z, ctrl, shift, KeyCommand::Undo, "Ctrl+Z", "undoes the last edit"},
    KeyBinding{GLFW_KEY_Z, ctrl | shift, 0, KeyCommand::Redo, "Ctrl+Shift+Z", "redoes the edit undone"},
    KeyBinding{GLFW_KEY_Y, ctrl, 0, KeyCommand::Redo, "Ctrl+Y", "redoes the edit undone"},
};

} // namespace

std::optional<KeyCommand> keyCommand(int key, int mods)
{
    for (const KeyBinding& binding : bindings) {
        if (binding.key == key && (mods & binding.required) == binding.required &&
            (mods & binding.forbidden) == 0) {
            return binding.command;
        }
    }
    return std::nullopt;
}

std::string keyNames(KeyCommand command)
{
    std::string names;
    for (const KeyBinding& binding : bindings) {
        if (binding.command == command && *binding.name != '\0') {
            names += (names.empty() ? "" : " or ") + std::string(binding.name);
        }
    }
    return names;
}

} // namespace platefit
