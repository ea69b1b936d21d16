#pragma once
// What the protocol editor's .cpp files share (private to them): the shown ranges, the reflowing
// form, and the sequential order's item data and text.
#include <QString>
#include <QVariant>
#include <vector>

#include "ulel/protocols/prescription.hpp"

class QFormLayout;
class QWidget;

namespace ulel::app::protocol_editor_parts {

inline constexpr double kShownMaxAngle_deg = 360.0;
inline constexpr double kShownMaxSpeed_degps = 10000.0;

/// A form that reflows: where a label and its field do not fit side by side, the field goes under its
/// label (narrow windows, longer French labels), so nothing is clipped.
QFormLayout* newForm(QWidget* box);

/// A sequential order as a combo box item's data, and back.
QVariant orderData(const std::vector<protocols::Joint>& order);
std::vector<protocols::Joint> orderFrom(const QVariant& v);
/// The joints' names in `order`, joined by arrows.
QString orderText(const std::vector<protocols::Joint>& order);

}  // namespace ulel::app::protocol_editor_parts
