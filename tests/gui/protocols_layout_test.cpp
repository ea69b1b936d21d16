// The protocols screen at 1280×800, 1920×1080 and 4K, in English and in (longer) French: the
// window keeps the size asked (its minimum fits 1280×800), no field, label, button or message of
// the editor is clipped (inside its parent, inside the scroll area's width, its text whole), and
// the preview's charts are wide enough for their titles and legends.
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>

#include "protocols_test_support.hpp"

namespace ulel::app::testing {
namespace {

class ProtocolsLayoutTest : public ProtocolsPageTest {
 protected:
  void TearDown() override {
    setLanguage(QStringLiteral("en"));
    ProtocolsPageTest::TearDown();
  }
  void setLanguage(const QString& language) {
    if (!station_) return;
    StationSettings s = station_->settings();
    s.language = language;
    station_->setSettings(s);
    station_->applyLanguage();
    QCoreApplication::processEvents();
  }
  void resizeTo(const QSize& size) {
    window_->resize(size);
    for (int i = 0; i < 5; ++i) {
      QCoreApplication::sendPostedEvents();
      QCoreApplication::processEvents();
    }
  }

  /// Every problem of the page's visible controls at this size (empty: none).
  [[nodiscard]] QStringList clippedControls() const {
    QStringList problems;
    auto* scroll = find<QScrollArea>(QStringLiteral("protocolEditorScroll"));
    QWidget* viewport = scroll->viewport();
    const auto name = [](const QWidget* w) {
      return QStringLiteral("%1 \"%2\"")
          .arg(QString::fromLatin1(w->metaObject()->className()),
               w->objectName().isEmpty() ? QStringLiteral("?") : w->objectName());
    };
    for (QWidget* w : page_->findChildren<QWidget*>()) {
      if (!w->isVisibleTo(page_)) continue;
      const bool control = qobject_cast<QLabel*>(w) || qobject_cast<QAbstractButton*>(w) ||
                           qobject_cast<QLineEdit*>(w) || qobject_cast<QComboBox*>(w) ||
                           qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QGroupBox*>(w) ||
                           qobject_cast<QPlainTextEdit*>(w) || qobject_cast<QChartView*>(w);
      if (!control) continue;
      // Inside item views (headers, cell editors) and a spin box's own line edit: the view's affair.
      bool skip = false;
      for (QWidget* a = w->parentWidget(); a != nullptr && a != page_; a = a->parentWidget())
        if (qobject_cast<QAbstractItemView*>(a) || qobject_cast<QAbstractSpinBox*>(a) || qobject_cast<QComboBox*>(a))
          skip = true;
      if (skip) continue;
      const QString what =
          name(w) +
          (qobject_cast<QLabel*>(w) ? QStringLiteral(" “%1”").arg(qobject_cast<QLabel*>(w)->text()) : QString());
      const QRect in_parent = w->geometry();
      if (!w->parentWidget()->rect().contains(in_parent))
        problems << QStringLiteral("%1 outside its parent (%2 in %3x%4)")
                        .arg(what)
                        .arg(QStringLiteral("%1,%2 %3x%4")
                                 .arg(in_parent.x())
                                 .arg(in_parent.y())
                                 .arg(in_parent.width())
                                 .arg(in_parent.height()))
                        .arg(w->parentWidget()->width())
                        .arg(w->parentWidget()->height());
      if (viewport->isAncestorOf(w)) {  // the editor scrolls vertically only: the width must fit
        const QRect r(w->mapTo(viewport, QPoint(0, 0)), w->size());
        if (r.left() < 0 || r.right() >= viewport->width())
          problems << QStringLiteral("%1 beyond the editor's width (%2..%3 of %4)")
                          .arg(what)
                          .arg(r.left())
                          .arg(r.right())
                          .arg(viewport->width());
      }
      if (w->width() < w->minimumSizeHint().width())
        problems << QStringLiteral("%1 narrower (%2) than its minimum (%3)")
                        .arg(what)
                        .arg(w->width())
                        .arg(w->minimumSizeHint().width());
      if (auto* l = qobject_cast<QLabel*>(w); l && !l->text().isEmpty()) {
        if (l->wordWrap()) {
          if (l->height() < l->heightForWidth(l->width()))
            problems << QStringLiteral("%1 cut at the bottom (%2 < %3)")
                            .arg(what)
                            .arg(l->height())
                            .arg(l->heightForWidth(l->width()));
        } else if (l->width() < l->fontMetrics().horizontalAdvance(l->text())) {
          problems << QStringLiteral("%1 cut (%2 < %3)")
                          .arg(what)
                          .arg(l->width())
                          .arg(l->fontMetrics().horizontalAdvance(l->text()));
        }
      }
      if (auto* b = qobject_cast<QAbstractButton*>(w); b && b->width() < b->sizeHint().width())
        problems << QStringLiteral("%1 text cut (%2 < %3)").arg(what).arg(b->width()).arg(b->sizeHint().width());
      if (auto* c = qobject_cast<QComboBox*>(w); c && c->width() < c->sizeHint().width())
        problems << QStringLiteral("%1 item cut (%2 < %3)").arg(what).arg(c->width()).arg(c->sizeHint().width());
    }
    // The charts: at least the minimum, and the title and the legend's names fit their width.
    for (const char* chart_name : {"previewPosition", "previewSpeed"}) {
      auto* view = find<QChartView>(QString::fromLatin1(chart_name));
      if (view->width() < ProtocolPreview::kChartMinWidth_px)
        problems << QStringLiteral("%1 only %2 px wide").arg(QString::fromLatin1(chart_name)).arg(view->width());
      const QFontMetrics title(view->chart()->titleFont());
      if (title.horizontalAdvance(view->chart()->title()) + 24 > view->width())
        problems << QStringLiteral("%1: title wider than the chart").arg(QString::fromLatin1(chart_name));
      int legend = 0;
      const QFontMetrics lf(view->chart()->legend()->font());
      for (QLegendMarker* m : view->chart()->legend()->markers())
        legend += lf.horizontalAdvance(m->label()) + 2 * lf.height() + 8;  // marker, label, spacing
      if (legend > view->width())
        problems << QStringLiteral("%1: legend (%2 px) wider than the chart")
                        .arg(QString::fromLatin1(chart_name))
                        .arg(legend);
    }
    return problems;
  }
};

TEST_F(ProtocolsLayoutTest, NothingOfTheEditorIsClippedFrom1280x800To4KInEnglishAndFrench) {
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  // A refused field: its message lines show (they were the first to be cut in a narrow column).
  auto* max = find<SiSpinBox>(QStringLiteral("max_elbow"));
  max->setValue(130.0);
  ASSERT_FALSE(page_->editor()->issueText("joints.elbow.max_rad").isEmpty());
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    setLanguage(language);
    for (const QSize size : {QSize(1280, 800), QSize(1920, 1080), QSize(3840, 2160), QSize(1280, 800)}) {
      resizeTo(size);
      const std::string at =
          language.toStdString() + " at " + std::to_string(size.width()) + "x" + std::to_string(size.height());
      EXPECT_EQ(window_->size(), size) << at << ": the window's minimum does not fit";
      const QStringList problems = clippedControls();
      EXPECT_TRUE(problems.isEmpty()) << at << ":\n" << problems.join(QLatin1Char('\n')).toStdString();
      // The preview gets its share: at least the charts' minimum, and most of the extra width
      // of a large screen.
      auto* split = find<QSplitter>(QStringLiteral("protocolsSplitter"));
      const QList<int> sizes = split->sizes();
      ASSERT_EQ(sizes.size(), 3);
      EXPECT_GE(sizes[2], ProtocolPreview::kChartMinWidth_px) << at;
      if (size.width() >= 1920) {
        EXPECT_GE(sizes[2], sizes[1]) << at;
      }
    }
  }
}

TEST_F(ProtocolsLayoutTest, ThePagesMinimumFitsA1280x800WindowInFrench) {
  setLanguage(QStringLiteral("fr"));
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  resizeTo(QSize(1280, 800));
  ASSERT_EQ(window_->size(), QSize(1280, 800));
  // What the window gives the page at 1280×800 holds the page's minimum: nothing is squeezed.
  const QSize min = page_->minimumSizeHint();
  EXPECT_LE(min.width(), page_->width());
  EXPECT_LE(min.height(), page_->height());
}

}  // namespace
}  // namespace ulel::app::testing
