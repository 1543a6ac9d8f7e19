#pragma once
// The heat model's constants (what they mean and where they come from: ThermalModel.h).

namespace fivrs::sim {

struct ThermalParameters {
  double bodyC = 37.0;
  double heatPerNewtonW = 1.0;         // W per N of cutting force at full speed, dry
  double irrigatedHeatFactor = 0.5;    // the share of that heat under irrigation
  double diffusivityMm2PerS = 0.3;
  double heatCapacityJPerMm3K = 2.3e-3;
  double irrigationTauS = 0.5;
  double ambientTauS = 60.0;
  double warningC = 45.0;
  double warningHoldS = 1.0;
  double warningHysteresisC = 0.5;
  double stepS = 0.05;  // conduction step (stable far beyond: alpha dt / h^2 = 0.015)
};

}  // namespace fivrs::sim
