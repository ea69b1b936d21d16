#pragma once
// What the protocols screen's tests share: the page in a logged-in station (setup mode), rows of
// its list found by id, clicks on the real widgets, and the shipped examples read from the source
// tree (the independent reference for what the embedded templates hold).
#include <QAbstractItemView>
#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <fstream>
#include <sstream>

#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"
#include "gui/protocols/protocol_preview.hpp"
#include "gui/protocols/protocols_page.hpp"
#include "gui/protocols/si_spin_box.hpp"
#include "gui_fixture.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace ulel::app::testing {

class ProtocolsPageTest : public GuiTest {
 protected:
  void SetUp() override {
    GuiTest::SetUp();
    station_->logIn(Actor::setupMode());
    for (StationPage* p : window_->pages())
      if (auto* pp = dynamic_cast<ProtocolsPage*>(p)) page_ = pp;
    ASSERT_NE(page_, nullptr) << "no protocols page in the station window";
    ASSERT_TRUE(window_->showPage(page_));
  }

  /// The row of a template or stored protocol (-1 if absent).
  int row(const QString& id, ProtocolListModel::Kind kind) const {
    for (int r = 0; r < page_->model()->rowCount(); ++r)
      if (page_->model()->entry(r).id == id && page_->model()->entry(r).kind == kind) return r;
    return -1;
  }
  /// Clicks the row in the list view, as the therapist does.
  void clickRow(int r) {
    auto* list = find<QTableView>(QStringLiteral("protocolList"));
    ASSERT_NE(list, nullptr);
    ASSERT_GE(r, 0);
    const QModelIndex index = page_->model()->index(r, 0);
    list->scrollTo(index);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(index).center());
    ASSERT_EQ(list->currentIndex().row(), r);
  }
  void click(const QString& button_name) {
    auto* b = find<QPushButton>(button_name);
    ASSERT_NE(b, nullptr);
    ASSERT_TRUE(b->isEnabled()) << button_name.toStdString() << " is disabled";
    QTest::mouseClick(b, Qt::LeftButton);
  }
  /// A new protocol from the template `id` (clicks the row, then "New from template").
  void newFromTemplate(const QString& id) {
    clickRow(row(id, ProtocolListModel::Kind::Template));
    click(QStringLiteral("useTemplateButton"));
    ASSERT_EQ(page_->draft(), ProtocolsPage::Draft::New);
  }
  /// Answers the open file dialog (import or export) with `path`.
  void answerFileDialog(const QString& dialog_name, const QString& path) {
    auto* d = page_->findChild<QFileDialog*>(dialog_name);
    ASSERT_NE(d, nullptr) << "no dialog " << dialog_name.toStdString();
    EXPECT_FALSE(d->isModal() && d->windowModality() == Qt::ApplicationModal);
    d->selectFile(path);
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept(), as the Open/Save button does
    QCoreApplication::processEvents();
  }
  [[nodiscard]] QString statusText() const { return find<QLabel>(QStringLiteral("protocolStatus"))->text(); }

  static std::string exampleText(const std::string& file) {
    std::ifstream in(std::string(ULEL_SOURCE_DIR) + "/protocols/examples/" + file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static protocols::Prescription example(const std::string& file) {
    return protocols::parseProtocol(exampleText(file));
  }

  ProtocolsPage* page_ = nullptr;
};

}  // namespace ulel::app::testing
