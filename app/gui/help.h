// The help overlay (F1): every key and mouse action of the window, in one table.
#pragma once

namespace qs::app {

struct KeyHelp {
  const char* keys;
  const char* action;
};
// The table the overlay shows (and the README repeats).
extern const KeyHelp kKeyHelp[];
extern const int kKeyHelpCount;

// Draws the overlay centred on the main viewport while `open`; closes it on its button.
void drawHelp(bool& open);

}  // namespace qs::app
