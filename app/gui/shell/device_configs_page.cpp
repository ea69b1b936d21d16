#include "gui/shell/device_configs_page.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableView>
#include <QVBoxLayout>

#include "gui/page_widgets.hpp"
#include "gui/shell/device_configs_model.hpp"
#include "gui/shell/shell_text.hpp"
#include "gui/station.hpp"
#include "text/enum_text.hpp"

namespace ulel::app {

DeviceConfigsPage::DeviceConfigsPage(Station& station, QWidget* parent) : StationPage(station, parent) {
  setObjectName(QStringLiteral("device-configurations"));
  model_ = new DeviceConfigsModel(this);
  joints_ = new DeviceJointsModel(this);
  auto* layout = new QVBoxLayout(this);
  heading_ = makePageHeading(this);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  list_ = makeRecordTable(this, QStringLiteral("deviceConfigList"), model_);
  joint_table_ = new QTableView(this);
  joint_table_->setObjectName(QStringLiteral("deviceJointTable"));
  joint_table_->setModel(joints_);
  joint_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  joint_table_->verticalHeader()->setVisible(false);
  joint_table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  joint_table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  details_ = new QLabel(this);
  details_->setObjectName(QStringLiteral("deviceConfigDetails"));
  details_->setWordWrap(true);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setVisible(false);
  layout->addWidget(heading_);
  layout->addWidget(note_);
  layout->addWidget(list_, 1);
  layout->addWidget(joint_table_);
  layout->addWidget(details_);
  layout->addWidget(message_);
  connect(list_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &DeviceConfigsPage::showSelected);
  connect(&station, &Station::actorChanged, this, [this] {
    if (!this->station().actor()) model_->setRows({});
  });
}

QString DeviceConfigsPage::title() const { return tr("Device configurations"); }

void DeviceConfigsPage::retranslate() {
  heading_->setText(tr("Device configurations"));
  note_->setText(
      tr("Read-only. Sessions run with the built-in default configuration (the model card's values) unless an "
         "administrator runs one from a file (ulel session run --config FILE; hardware/examples/device-config.json "
         "is the default written out). Each session keeps the configuration it ran with; the list shows each one "
         "and how many sessions used it."));
  model_->retranslate();
  joints_->retranslate();
  showSelected();
}

void DeviceConfigsPage::reload() {
  const auto& actor = station().actor();
  if (!actor) return;
  try {
    model_->setRows(deviceConfigUses(station().services().devices().sessionsByConfig(*actor)));
    message_->setVisible(false);
    list_->resizeColumnsToContents();
    list_->selectRow(0);
  } catch (...) {
    model_->setRows({});
    message_->setText(ShellText::errorMessage(std::current_exception()));
    message_->setVisible(true);
  }
  showSelected();
}

void DeviceConfigsPage::showSelected() {
  const DeviceConfigUse* u = model_->rowAt(list_->currentIndex().row());
  joints_->setConfig(u != nullptr ? u->config : std::nullopt);
  if (u == nullptr || !u->config) {
    details_->setText(u != nullptr ? u->problem : QString());
    return;
  }
  const model::DeviceConfig& c = *u->config;
  const QLocale l;
  details_->setText(tr("Links: l1 %1 m, l2 %2 m, l3 %3 m, l4 %4 m, r3 %5 m. Gravity %6 m/s². Longest session %7 min. "
                       "Default observer: %8. Reflected motor inertia in the nominal model: %9.")
                        .arg(l.toString(c.geometry.l1_m, 'f', 3), l.toString(c.geometry.l2_m, 'f', 3),
                             l.toString(c.geometry.l3_m, 'f', 3), l.toString(c.geometry.l4_m, 'f', 3),
                             l.toString(c.geometry.r3_m, 'f', 3), l.toString(c.geometry.gravity_mps2, 'f', 2),
                             l.toString(c.max_session_s / 60.0, 'f', 0), observerTitle(c.default_observer),
                             c.nominal_model_includes_reflected_inertia ? tr("yes") : tr("no")));
}

}  // namespace ulel::app
