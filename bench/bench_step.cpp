// One step of the simulation loop (reference -> hover operating point -> paper controller ->
// actuators -> dynamics -> integrator, as simulate() runs it) for every model x integrator x hover
// feedforward. Each iteration flies the whole paper mission (12 s at 1 kHz) into a sink that keeps
// nothing and only the first and last samples are written, so `per_step` is the mean cost of one
// step over the mission, without output.
//
// A new model, integrator or hover feedforward is one line in its table below. The full-pose law
// (controller.law: full_pose, scenarios/fullpose_paper_pitch18.yaml: the same mission) runs as
// BM_Step/<model>/<integrator>/full_pose beside the paper law's, in the same benchmark run. The air
// variants (BM_Step/<model>/<integrator>/theorem/<air>) fly the same mission in wind: a mean wind,
// a gust and Dryden turbulence on the drag of Luukkonen's vehicle (model.md §13), and the same with
// rotor drag; against the still-air BM_Step of the same model and integrator they give the cost of
// the wind models.
#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>

#include "bench_fixtures.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/wind.hpp"
#include "tiltsim/sim/time_grid.hpp"
#include "tiltsim/trim/trim.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace tiltsim::bench {
namespace {

struct Variant {
  const char* name;
  std::function<void(Scenario&)> apply;
};

const Variant kModels[] = {
    {"rigid_body", [](Scenario& s) { s.sim.model = DynamicsModel::kRigidBody; }},
    {"paper", [](Scenario& s) { s.sim.model = DynamicsModel::kPaper; }},
};
const Variant kIntegrators[] = {
    {"euler", [](Scenario& s) { s.sim.integrator = Integrator::kEuler; }},
    {"rk4", [](Scenario& s) { s.sim.integrator = Integrator::kRk4; }},
};
const Variant kHovers[] = {
    {"theorem", [](Scenario& s) { std::get<ClosedLoop>(s.control).hover = HoverMode::kTheorem; }},
    // The trim schedule is solved here, once, as the scenario loader does before a run: every
    // simulate() then finds it in the cache (trim_schedule.hpp) and the benchmark times the steps,
    // which look the operating point up in it.
    {"trim",
     [](Scenario& s) {
       ClosedLoop& loop = std::get<ClosedLoop>(s.control);
       loop.hover = HoverMode::kTrim;
       shared_trim_schedule(s.vehicle, loop.reference.attitude(), trim_limits(s.vehicle));
     }},
};

const Variant kAirs[] = {
    {"wind",
     [](Scenario& s) {
       s.vehicle.linear_drag = {0.25, 0.25, 0.25};
       s.wind.enabled = true;
       s.wind.mean = {0.0, 3.0, 0.0};
       s.wind.gusts = {Gust{6.0, 2.0, {3.0, 0.0, 0.0}}};
       s.wind.turbulence = mil_f_8785c_low_altitude(15.4, kLowAltitudeMin);
       s.wind.turbulence->airspeed = default_turbulence_airspeed(s.wind.mean);
     }},
    {"wind_rotor_drag",
     [](Scenario& s) {
       kAirs[0].apply(s);
       s.vehicle.rotor_drag_coefficient = 1e-4;
     }},
};

void run_mission(benchmark::State& st, const Scenario& scenario) {
  const long steps = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
  NullSink sink;
  for (auto _ : st) {
    RunResult result = simulate(scenario, sink);
    benchmark::DoNotOptimize(result);
  }
  st.SetItemsProcessed(st.iterations() * steps);
  st.counters["per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

}  // namespace

void register_step_benchmarks() {
  for (const Variant& model : kModels) {
    for (const Variant& integrator : kIntegrators) {
      for (const Variant& hover : kHovers) {
        Scenario scenario = paper_scenario();
        model.apply(scenario);
        integrator.apply(scenario);
        hover.apply(scenario);
        scenario.output.every = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
        const std::string name =
            std::string("BM_Step/") + model.name + "/" + integrator.name + "/" + hover.name;
        benchmark::RegisterBenchmark(name.c_str(), [scenario](benchmark::State& st) {
          run_mission(st, scenario);
        })->Unit(benchmark::kMillisecond);
      }
      Scenario full_pose = load_scenario(source_path("scenarios/fullpose_paper_pitch18.yaml"));
      model.apply(full_pose);
      integrator.apply(full_pose);
      full_pose.output.every = TimeGrid::steps_for(full_pose.sim.dt, full_pose.sim.duration);
      const std::string name =
          std::string("BM_Step/") + model.name + "/" + integrator.name + "/full_pose";
      benchmark::RegisterBenchmark(name.c_str(), [full_pose](benchmark::State& st) {
        run_mission(st, full_pose);
      })->Unit(benchmark::kMillisecond);
    }
  }
  for (const Variant& model : kModels) {
    for (const Variant& integrator : kIntegrators) {
      for (const Variant& air : kAirs) {
        Scenario scenario = paper_scenario();
        model.apply(scenario);
        integrator.apply(scenario);
        kHovers[0].apply(scenario);
        air.apply(scenario);
        scenario.output.every = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
        const std::string name = std::string("BM_Step/") + model.name + "/" + integrator.name +
                                 "/" + kHovers[0].name + "/" + air.name;
        benchmark::RegisterBenchmark(name.c_str(), [scenario](benchmark::State& st) {
          run_mission(st, scenario);
        })->Unit(benchmark::kMillisecond);
      }
    }
  }
  // The paper mission (rigid body, Euler, theorem hover) with the feedback stage (controller at
  // 200 Hz, 5 ms late, mocap-grade noise: scenarios/paper_pitch18_sensor_noise.yaml) and with a
  // rotor fault from t = 6 s, against BM_Step/rigid_body/euler/theorem in the same run.
  Scenario noisy = load_scenario(source_path("scenarios/paper_pitch18_sensor_noise.yaml"));
  noisy.output.every = TimeGrid::steps_for(noisy.sim.dt, noisy.sim.duration);
  benchmark::RegisterBenchmark("BM_Step/rigid_body/euler/theorem/feedback",
                               [noisy](benchmark::State& st) { run_mission(st, noisy); })
      ->Unit(benchmark::kMillisecond);
  Scenario faulty = noisy;
  faulty.faults = {Fault{6.0, FaultKind::kRotor, 0, 0.7}};
  benchmark::RegisterBenchmark("BM_Step/rigid_body/euler/theorem/feedback_fault",
                               [faulty](benchmark::State& st) { run_mission(st, faulty); })
      ->Unit(benchmark::kMillisecond);
  // Every model of the real world at once: the feedback stage and the fault above, in the wind of
  // kAirs (mean wind, gust, Dryden turbulence, drag on the air-relative velocity), and the same
  // with rotor drag too; against BM_Step/rigid_body/euler/theorem in the same run.
  for (const Variant& air : kAirs) {
    Scenario all = faulty;
    air.apply(all);
    const std::string name = std::string("BM_Step/rigid_body/euler/theorem/all_models_") + air.name;
    benchmark::RegisterBenchmark(name.c_str(), [all](benchmark::State& st) {
      run_mission(st, all);
    })->Unit(benchmark::kMillisecond);
  }
}

}  // namespace tiltsim::bench
