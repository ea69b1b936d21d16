#pragma once
// One screen of the station's main window (patients, protocols, session, review, settings,
// admin). A page shows models over the app's services and holds no business rule.
// Language: a page retranslates every visible string in retranslate(), which the base calls on
// QEvent::LanguageChange (a live language switch, no restart) and the main window also calls
// once after construction.
#include <QEvent>
#include <QString>
#include <QWidget>
#include <functional>

namespace ulel::app {

class Station;

/// The audit action of edits discarded at a log-off (the subject names the record).
inline constexpr const char* kDraftDiscardAction = "gui.draft-discard";

/// What `ulel gui --tour DIR` hands each page: it saves a PNG of the whole window.
class TourCamera {
 public:
  virtual ~TourCamera() = default;
  /// Writes DIR/<name>.png of the main window as it is now (name: lower-case, dashes).
  virtual void shoot(const QString& name) = 0;
  /// DIR, for pages that also write files (the review page writes the PDF report there).
  [[nodiscard]] virtual QString outputDirectory() const = 0;
};

class StationPage : public QWidget {
  Q_OBJECT
 public:
  explicit StationPage(Station& station, QWidget* parent = nullptr) : QWidget(parent), station_(station) {}

  /// The page's name in the navigation (translated).
  [[nodiscard]] virtual QString title() const = 0;
  /// Only admins see the page (accounts, audit, device configurations).
  [[nodiscard]] virtual bool adminOnly() const { return false; }
  /// Re-reads every translated string; also called after a language switch.
  virtual void retranslate() = 0;
  /// Called when the page becomes the visible one (refresh models here).
  virtual void activated() {}
  /// The tour (`ulel gui --tour DIR`): the page is shown; it shoots each of its states (a page
  /// with a form or a running session drives its own widgets to show them). Default: one shot.
  virtual void tour(TourCamera& camera) { camera.shoot(objectName()); }
  /// The page holds edits not saved yet (a patient's or a protocol's form).
  [[nodiscard]] virtual bool hasUnsavedChanges() const { return false; }
  /// May the therapist leave the page (another screen, log off) now? True if nothing would be
  /// lost. Otherwise the page asks inline (Save / Discard / Keep editing, never a modal dialog)
  /// and returns false; `proceed` runs once the edits are saved or discarded.
  virtual bool requestLeave(std::function<void()> proceed) {
    (void)proceed;
    return true;
  }

 Q_SIGNALS:
  /// The page's title changed (after a language switch).
  void titleChanged();

 protected:
  [[nodiscard]] Station& station() const noexcept { return station_; }
  void changeEvent(QEvent* e) override {
    if (e->type() == QEvent::LanguageChange) {
      retranslate();
      Q_EMIT titleChanged();
    }
    QWidget::changeEvent(e);
  }

 private:
  Station& station_;
};

}  // namespace ulel::app
