#include "text/joint_text.hpp"

#include <QCoreApplication>
#include <array>

#include "ulel/angles.hpp"
#include "ulel/joints.hpp"

namespace ulel::app {
namespace {
// The stable names, in the order of ulel::kJointNames, marked for translation.
constexpr std::array<const char*, kJoints> kLabels{
    QT_TRANSLATE_NOOP("joint", "shoulder"), QT_TRANSLATE_NOOP("joint", "elbow"), QT_TRANSLATE_NOOP("joint", "wrist")};
}  // namespace

QString jointKey(int joint) { return QString::fromLatin1(jointNameOf(joint).data()); }

QString jointLabel(int joint) {
  if (joint < 0 || joint >= kJoints) return QCoreApplication::translate("joint", "unknown joint");
  return QCoreApplication::translate("joint", kLabels[static_cast<std::size_t>(joint)]);
}

QString degreesText(double rad, int decimals, const QLocale& locale) {
  return locale.toString(radToDeg(rad), 'f', decimals);
}

}  // namespace ulel::app
