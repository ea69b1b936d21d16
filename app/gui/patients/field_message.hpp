#pragma once
// A message under one field of a form: a warning icon and the text, in the error colour.
// Hidden while empty. The icon and the words carry the meaning; the colour only repeats it.
#include <QString>
#include <QWidget>

class QLabel;

namespace ulel::app {

class FieldMessage : public QWidget {
  Q_OBJECT
 public:
  /// `name`: the object name of the text label (tests find it), e.g. "birthDateError".
  explicit FieldMessage(const QString& name, QWidget* parent = nullptr);
  void setMessage(const QString& text);  ///< empty hides it
  void clear() { setMessage(QString()); }
  [[nodiscard]] QString message() const;

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void updateIcon();
  QLabel* icon_ = nullptr;
  QLabel* text_ = nullptr;
};

}  // namespace ulel::app
