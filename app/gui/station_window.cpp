#include "gui/station_window.hpp"

#include "gui/main_window.hpp"
#include "gui/patients/patients_page.hpp"
#include "gui/protocols/protocols_page.hpp"
#include "gui/review/review_page.hpp"
#include "gui/session/session_page.hpp"
#include "gui/shell/accounts_page.hpp"
#include "gui/shell/audit_page.hpp"
#include "gui/shell/device_configs_page.hpp"
#include "gui/shell/inactivity_monitor.hpp"
#include "gui/shell/login_screen.hpp"
#include "gui/shell/settings_page.hpp"
#include "gui/station.hpp"

namespace ulel::app {

std::unique_ptr<MainWindow> buildStationWindow(Station& station) {
  auto window = std::make_unique<MainWindow>(station);
  window->setLoginScreen(new LoginScreen(station));
  new InactivityMonitor(station, window.get());  // auto log-off (owned by the window)
  // The pages, in navigation order: patients, protocols, session, review, settings, admin.
  window->addPage(new PatientsPage(station));
  window->addPage(new ProtocolsPage(station));
  window->addPage(new SessionPage(station));
  window->addPage(new ReviewPage(station));
  window->addPage(new SettingsPage(station));
  window->addPage(new AccountsPage(station));       // admins only
  window->addPage(new AuditPage(station));          // admins only
  window->addPage(new DeviceConfigsPage(station));  // admins only
  return window;
}

}  // namespace ulel::app
