#pragma once
// Device geometry (model card, "Frames and geometry"). Lengths in m.
namespace ulel::model {

struct Geometry {
  double l1_m = 0.30;          ///< shoulder-to-elbow distance (DH d2)
  double l2_m = 0.25;          ///< elbow-to-wrist distance (DH d3)
  double r3_m = 0.02;          ///< wrist offset along z3 (DH r3)
  double l3_m = 0.08;          ///< hand point P = [l3, 0, l4] in frame 3
  double l4_m = 0.0;           ///< hand point P = [l3, 0, l4] in frame 3
  double gravity_mps2 = 9.81;  ///< g, acting along +x0
};

}  // namespace ulel::model
