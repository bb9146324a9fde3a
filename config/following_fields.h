#pragma once
// The numeric keys of the car-following scenario's [road], [vehicles.lead] / [vehicles.ego]
// and [pedal] tables (config/number_fields.h): the one list the reader, the effective
// scenario and the scenarios/README.md check use. Defaults are the structs' own.

#include <array>

#include "config/number_fields.h"
#include "sim/car/pedal.h"
#include "sim/car/road_world.h"
#include "sim/car/vehicle_params.h"

namespace satsim::config {

inline constexpr std::array<NumberField<car::WorldParams>, 3> kRoadFields{{
    {"initial_gap_m", &car::WorldParams::initial_gap_m, open_closed(0.0, 500.0), "m"},
    {"initial_speed_mps", &car::WorldParams::initial_speed_mps, closed(0.0, 60.0), "m/s"},
    {"reset_gap_m", &car::WorldParams::reset_gap_m, open_closed(0.0, 500.0), "m"},
}};

inline constexpr std::array<NumberField<car::VehicleParams>, 6> kVehicleFields{{
    {"mass_kg", &car::VehicleParams::mass_kg, closed(100.0, 50000.0), "kg"},
    {"drag_coefficient", &car::VehicleParams::drag_coefficient, closed(0.0, 2.0), ""},
    {"frontal_area_m2", &car::VehicleParams::frontal_area_m2, closed(0.1, 20.0), "m^2"},
    {"rolling_resistance", &car::VehicleParams::rolling_resistance, closed(0.0, 0.1), ""},
    {"length_m", &car::VehicleParams::length_m, closed(1.0, 20.0), "m"},
    {"tyre_friction", &car::VehicleParams::tyre_friction, closed(0.1, 2.0), ""},
}};

inline constexpr std::array<NumberField<car::PedalParams>, 5> kPedalFields{{
    {"travel_m", &car::PedalParams::travel_m, open_closed(0.0, 0.5), "m"},
    {"moving_mass_kg", &car::PedalParams::moving_mass_kg, open_closed(0.0, 20.0), "kg"},
    {"spring_preload_N", &car::PedalParams::spring_preload_N, closed(0.0, 500.0), "N"},
    {"spring_stiffness_Npm", &car::PedalParams::spring_stiffness_Npm, closed(0.0, 100000.0), "N/m"},
    {"damping_Nspm", &car::PedalParams::damping_Nspm, closed(0.0, 10000.0), "N s/m"},
}};

}  // namespace satsim::config
