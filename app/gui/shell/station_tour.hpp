#pragma once
// `ulel gui --tour DIR`: a look at the whole station without a display (the offscreen platform),
// for documentation. In a scratch database of its own (a temporary directory, removed at the end:
// nothing of the tour lands in the user's database or stays with its accounts) it
//   1. shoots the first-admin screen of the empty database (first-admin.png);
//   2. creates the tour's accounts, an admin and a therapist, with random passwords that are
//      never shown, and seeds the demo clinic as the therapist (demo_clinic.hpp);
//   3. shoots the log-in screen (login.png), a refused log-in (login-failed.png), then logs in
//      as the admin through the log-in screen, so that every page is visible;
//   4. walks MainWindow::pages() in order: shows each and calls its tour(camera) (the pages shoot
//      their own states; the review page also writes the PDF report into DIR).
// The screenshots are DIR/<name>.png of the whole 1280×800 window, in the station's language.
#include <QString>
#include <functional>
#include <initializer_list>
#include <stdexcept>

#include "text/ui_text.hpp"

namespace ulel::app {

/// The tour cannot write its screenshots or make its scratch database (context "StationTour").
class StationTourError : public std::runtime_error {
 public:
  explicit StationTourError(const char* source, std::initializer_list<UiText> args = {})
      : std::runtime_error(UiText("StationTour", source, args).english().toStdString()),
        message_("StationTour", source, args) {}
  [[nodiscard]] const UiText& message() const noexcept { return message_; }

 private:
  UiText message_;
};

/// Where the tour reports each file it writes (the CLI prints it).
using TourLog = std::function<void(const QString& line)>;

/// Runs the tour into `dir` (created if missing). Returns the exit code (0: every screen written);
/// throws StationTourError if DIR cannot be written, and what the services throw.
int runStationTour(const QString& dir, const TourLog& log);

}  // namespace ulel::app
