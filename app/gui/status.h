// The status line (simulated time, steps/s, real-time factor, particles, contacts, cells, r_u,
// frames/s) and the one-line caption that says what is happening, for the classroom.
#pragma once

#include <string>
#include <vector>

#include "app/gui/state.h"

struct ImFont;

namespace qs::app {

// "t = ... s | ... steps/s | real time x ... | ... | playing, flat out" (steps_per_frame 0:
// flat out, else that many steps per frame).
std::string statusLine(const GuiState& g, bool playing, int steps_per_frame);
// E.g. "Liquefied: the pore water carries the load, effective stress is nearly zero (r_u = 0.95)".
std::string captionLine(const Snapshot& s);

// Draws the status line as a bar along the bottom of the main viewport; returns its height.
float drawStatusBar(const GuiState& g, bool playing, int steps_per_frame);
// `text` in lines at most `wrap` pixels wide at the font's `size`, broken at spaces only.
std::vector<std::string> wrapAtSpaces(ImFont* font, float size, float wrap, const std::string& text);
// Draws the caption large, centred over [x0, x1], its last line ending at y_bottom.
void drawCaption(const GuiState& g, float x0, float x1, float y_bottom);

}  // namespace qs::app
