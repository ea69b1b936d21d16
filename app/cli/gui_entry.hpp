#pragma once
// How `ulel gui` reaches the station without the command line linking the GUI: the executable
// (main.cpp) registers the station's two entry points here before it dispatches a command.
#include <QString>
#include <memory>

#include "storage/station_database.hpp"

namespace ulel::app {

struct GuiEntry {
  /// Opens the station's window on `db` and runs the event loop; with add_demo_clinic, on a new
  /// database (no patients, no login accounts), first adds the demo clinic. Returns the exit code.
  int (*open_station)(std::unique_ptr<Database> db, bool add_demo_clinic) = nullptr;
  /// `ulel gui --tour DIR` (gui/shell/station_tour.hpp).
  int (*run_tour)(const QString& dir) = nullptr;
};

/// Called once by main() before the command runs.
void setGuiEntry(const GuiEntry& entry);

}  // namespace ulel::app
