#include "gui/patients/field_message.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>

namespace ulel::app {

FieldMessage::FieldMessage(const QString& name, QWidget* parent) : QWidget(parent) {
  setObjectName(name + QStringLiteral("Box"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 2, 0, 4);
  layout->setSpacing(6);
  icon_ = new QLabel(this);
  icon_->setAlignment(Qt::AlignTop);
  text_ = new QLabel(this);
  text_->setObjectName(name);
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::PlainText);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  text_->setStyleSheet(QStringLiteral("color: #b71c1c;"));
  layout->addWidget(icon_);
  layout->addWidget(text_, 1);
  updateIcon();
  setVisible(false);
}

void FieldMessage::setMessage(const QString& text) {
  text_->setText(text);
  text_->setAccessibleName(text);
  setVisible(!text.isEmpty());
}

QString FieldMessage::message() const { return text_->text(); }

void FieldMessage::changeEvent(QEvent* e) {
  if (e->type() == QEvent::StyleChange) updateIcon();
  QWidget::changeEvent(e);
}

void FieldMessage::updateIcon() {
  const int size = style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, this);
  icon_->setPixmap(style()
                       ->standardIcon(QStyle::SP_MessageBoxWarning, nullptr, this)
                       .pixmap(QSize(size, size), devicePixelRatioF()));
}

}  // namespace ulel::app
