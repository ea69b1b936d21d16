#pragma once
// Builds the station's main window with its log-in screen and every page, in navigation
// order. `ulel gui`, the tour and the GUI tests all use this one function.
#include <memory>

namespace ulel::app {

class MainWindow;
class Station;

[[nodiscard]] std::unique_ptr<MainWindow> buildStationWindow(Station& station);

}  // namespace ulel::app
