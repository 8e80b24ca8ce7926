#pragma once
// The help overlay (F1 or ?, help_overlay.cpp): every key, in one place, over the tool. A free
// function of its one state, whether it is shown (its close box and Close clear it).

namespace candide::gui {

void draw_help_overlay(bool& shown);

}  // namespace candide::gui
