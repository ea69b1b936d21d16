#include "gui/protocols/protocol_editor.hpp"

// The validation issues next to the fields they name (icon, text, the input's frame), the others at the top.
#include <QLabel>
#include <QStringList>
#include <QStyle>

#include "text/error_text.hpp"

namespace ulel::app {

void ProtocolEditor::showIssues(const std::vector<protocols::ValidationIssue>& refusals,
                                const std::vector<protocols::ValidationIssue>& warnings) {
  std::map<std::string, QStringList> refused, warned;
  QStringList general;
  const auto sort = [&](const std::vector<protocols::ValidationIssue>& issues, std::map<std::string, QStringList>& into,
                        const QString& general_prefix) {
    for (const auto& i : issues) {
      const QString text = errorText(i.code, i.params, i.message);
      if (fields_.count(i.field))
        into[i.field] << text;
      else
        general << general_prefix + text;
    }
  };
  sort(refusals, refused, tr("Refused: "));
  sort(warnings, warned, tr("For this patient: "));
  std::vector<QStringList> lines(field_uis_.size());
  std::vector<bool> is_refused(field_uis_.size(), false);
  for (const auto& [name, texts] : refused) {
    const size_t k = fields_.at(name);
    is_refused[k] = true;
    for (const QString& t : texts) lines[k] << t;
  }
  for (const auto& [name, texts] : warned)
    for (const QString& t : texts) lines[fields_.at(name)] << tr("For this patient: %1").arg(t);
  for (size_t k = 0; k < field_uis_.size(); ++k) {
    const Field& f = field_uis_[k];
    QWidget* line = f.message->parentWidget();
    if (lines[k].isEmpty()) {
      f.message->clear();
      line->hide();
      f.input->setStyleSheet(QString());
      f.input->setToolTip(QString());
      continue;
    }
    const QString text = lines[k].join(QLatin1Char('\n'));
    f.message->setText(text);
    f.message->setStyleSheet(is_refused[k] ? QStringLiteral("color: #b00020;") : QStringLiteral("color: #8a5300;"));
    const int px = style()->pixelMetric(QStyle::PM_SmallIconSize);
    line->findChild<QLabel*>(QStringLiteral("icon"))
        ->setPixmap(style()
                        ->standardIcon(is_refused[k] ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning)
                        .pixmap(px, px));
    line->show();
    // Only the input's own frame: a selector, so the mark does not spread to the input's children.
    f.input->setStyleSheet(
        QStringLiteral("#%1 { border: 2px solid %2; }")
            .arg(f.input->objectName(), is_refused[k] ? QStringLiteral("#b00020") : QStringLiteral("#c77700")));
    f.input->setToolTip(text);
  }
  general_issues_->setText(general.join(QLatin1Char('\n')));
  general_issues_->setVisible(!general.isEmpty());
}

QString ProtocolEditor::issueText(const std::string& field) const {
  const auto it = fields_.find(field);
  return it == fields_.end() ? QString() : field_uis_[it->second].message->text();
}

QWidget* ProtocolEditor::input(const std::string& field) const {
  const auto it = fields_.find(field);
  return it == fields_.end() ? nullptr : field_uis_[it->second].input;
}

}  // namespace ulel::app
