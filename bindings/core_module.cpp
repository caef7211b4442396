// pybind11 adapters only: arrays in and out, exceptions mapped to Python ones, GIL released
// while the engine steps. All physics lives in core/.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "dlsm/bond_network.hpp"
#include "dlsm/build_target.hpp"
#include "dlsm/calibration.hpp"
#include "dlsm/drying_schedule.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/events.hpp"
#include "dlsm/lattice.hpp"
#include "dlsm/model.hpp"
#include "dlsm/parameters.hpp"
#include "dlsm/portable_math.hpp"
#include "dlsm/restraint.hpp"

namespace py = pybind11;
using namespace dlsm;

namespace {

/// A numpy view of an engine vector; `owner` keeps the engine object alive.
template <class T>
py::array_t<T> view(std::vector<T>& v, py::handle owner, bool writeable = false) {
  py::array_t<T> a({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))},
                   v.data(), owner);
  if (!writeable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

template <class T>
std::vector<T> to_vector(py::array_t<T, py::array::c_style | py::array::forcecast> a) {
  return std::vector<T>(a.data(), a.data() + a.size());
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "DLSM engine (C++17 core)";
  m.attr("__version__") = DLSM_VERSION;
  m.attr("build_target") = build_target();  // compiler and instruction set of the engine
#ifdef DLSM_HAVE_OPENMP
  m.attr("openmp") = true;
#else
  m.attr("openmp") = false;
#endif

  static py::exception<NumericalInstability> instability(m, "NumericalInstabilityError",
                                                         PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidParameter& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const NumericalInstability& e) {
      py::set_error(instability, e.what());
    }
  });

  py::enum_<Formulation>(m, "Formulation")
      .value("three_d", Formulation::ThreeD)
      .value("plane_stress", Formulation::PlaneStress)
      .value("plane_strain", Formulation::PlaneStrain);
  py::class_<SpringStiffness>(m, "SpringStiffness")
      .def_readonly("k_n", &SpringStiffness::k_n)
      .def_readonly("k_s", &SpringStiffness::k_s);
  m.def("calibrate", &calibrate, py::arg("E"), py::arg("nu"), py::arg("alpha"),
        py::arg("formulation"), "k_n, k_s from E, nu, alpha (paper eqs 1-3)");
  m.def("max_poisson_ratio", &max_poisson_ratio);
  m.def("fracture_softening_strain", &fracture_softening_strain, py::arg("dim"), py::arg("spacing"),
        py::arg("thickness"), py::arg("k_n"), py::arg("failure_strain"), py::arg("fracture_energy"),
        "eps_f = u_f / l0 of the softening law for a fracture energy G_f [J/m^2] (calibration.hpp)");
  m.def("exponent_from_volumetric_strain", &exponent_from_volumetric_strain,
        "a = -ln(1 - eps_v^f / 3) (paper eq 14)");
  m.def("expm1_portable", &expm1_portable, py::arg("x"),
        "e^x - 1, with the same bits on every machine (the engine's drying law, eq 5)");
  m.def("log1p_portable", &log1p_portable, py::arg("y"),
        "ln(1 + y), with the same bits on every machine (eq 14)");

  py::enum_<DryingLaw>(m, "DryingLaw")
      .value("exponential", DryingLaw::Exponential)
      .value("linear", DryingLaw::Linear);
  py::class_<DryingSchedule>(m, "DryingSchedule")
      .def(py::init<>())
      .def_readwrite("law", &DryingSchedule::law)
      .def_readwrite("a", &DryingSchedule::a)
      .def_readwrite("eps_v_final", &DryingSchedule::eps_v_final)
      .def_readwrite("tau", &DryingSchedule::tau)
      .def_readwrite("w0", &DryingSchedule::w0)
      .def_readwrite("w_final", &DryingSchedule::w_final)
      .def("validate", &DryingSchedule::validate)
      .def("shrinkage_strain", &DryingSchedule::shrinkage_strain, py::arg("t"))
      .def("water_content", &DryingSchedule::water_content, py::arg("t"));

  py::class_<Lattice>(m, "Lattice")
      .def_readonly("dim", &Lattice::dim)
      .def_readonly("spacing", &Lattice::spacing)
      .def_readonly("thickness", &Lattice::thickness)
      .def_readonly("volume", &Lattice::volume)
      .def_property_readonly("shape", [](const Lattice& L) { return py::make_tuple(L.n[0], L.n[1], L.n[2]); })
      .def_property_readonly("extent", [](const Lattice& L) {
        return py::make_tuple(L.extent[0], L.extent[1], L.extent[2]); })
      .def_property_readonly("n_particles", &Lattice::n_particles)
      .def_property_readonly("n_bonds", &Lattice::n_bonds)
      .def("alpha", &Lattice::alpha)
      .def("rest_lengths", [](const Lattice& L) { auto l = L.rest_lengths(); return py::array_t<double>(l.size(), l.data()); })
      .def_property_readonly("x0", [](const Lattice& L) {
        py::array_t<double> a({static_cast<py::ssize_t>(L.n_particles()), static_cast<py::ssize_t>(L.dim)});
        auto r = a.mutable_unchecked<2>();
        for (std::size_t p = 0; p < L.n_particles(); ++p)
          for (int c = 0; c < L.dim; ++c) r(p, c) = L.x0[c][p];
        return a; })
      .def_property_readonly("bonds", [](const Lattice& L) {
        py::array_t<std::int32_t> a({static_cast<py::ssize_t>(L.n_bonds()), py::ssize_t(2)});
        auto r = a.mutable_unchecked<2>();
        for (std::size_t b = 0; b < L.n_bonds(); ++b) { r(b, 0) = L.bond_i[b]; r(b, 1) = L.bond_j[b]; }
        return a; });
  m.def("hexagonal_lattice", &hexagonal_lattice, py::arg("lx"), py::arg("ly"), py::arg("d"),
        py::arg("thickness"));
  m.def("cubic_lattice", &cubic_lattice, py::arg("lx"), py::arg("ly"), py::arg("lz"), py::arg("d"));
  m.def("packed_lattice", [](int dim, py::array_t<double, py::array::c_style | py::array::forcecast> x,
                             py::array_t<std::int32_t, py::array::c_style | py::array::forcecast> bonds,
                             double spacing, double thickness, std::vector<double> extent) {
          if (x.ndim() != 2 || x.shape(1) != dim) throw InvalidParameter("packing positions: expected an N x dim array");
          if (bonds.ndim() != 2 || bonds.shape(1) != 2) throw InvalidParameter("packing bonds: expected an M x 2 array");
          if (extent.size() != static_cast<std::size_t>(dim)) throw InvalidParameter("packing extent: expected dim values");
          double ext[3] = {0, 0, 0};
          for (int c = 0; c < dim; ++c) ext[c] = extent[c];
          std::vector<double> xs(x.data(), x.data() + x.size());
          std::vector<std::int32_t> bs(bonds.data(), bonds.data() + bonds.size());
          return packed_lattice(dim, xs, bs, spacing, thickness, ext); },
        py::arg("dim"), py::arg("positions"), py::arg("bonds"), py::arg("spacing"), py::arg("thickness"),
        py::arg("extent"));
  m.def("jitter", &jitter, py::arg("lattice"), py::arg("amplitude"), py::arg("seed"));
  m.def("weak_bond_count", &weak_bond_count, py::arg("n_bonds"), py::arg("ratio"),
        "round(ratio x n_bonds): how many water bonds are weak (the one rounding rule)");
  m.def("choose_weak_bonds", [](std::size_t n, double ratio, std::uint64_t seed) {
          auto v = choose_weak_bonds(n, ratio, seed);
          return py::array_t<std::int32_t>(v.size(), v.data()); },
        py::arg("n_bonds"), py::arg("ratio"), py::arg("seed"));

  py::class_<Restraints>(m, "Restraints")
      .def(py::init<>())
      .def(py::init([](py::array_t<std::int32_t> p, py::array_t<double> k, py::array_t<double> cap,
                       py::array_t<std::uint8_t> mask) {
             Restraints r;
             auto pv = to_vector<std::int32_t>(p);
             auto kv = to_vector<double>(k), cv = to_vector<double>(cap);
             auto mv = to_vector<std::uint8_t>(mask);
             if (kv.size() != pv.size() || cv.size() != pv.size() || mv.size() != pv.size())
               throw InvalidParameter("restraint arrays: particle, stiffness, capacity and mask must have equal lengths");
             for (std::size_t i = 0; i < pv.size(); ++i) r.add(pv[i], kv[i], cv[i], mv[i]);
             return r; }),
           py::arg("particle"), py::arg("stiffness"), py::arg("capacity"), py::arg("mask"))
      .def("__len__", &Restraints::size);

  py::enum_<EventKind>(m, "EventKind")
      .value("water_bond_failure", EventKind::water_bond_failure)
      .value("spring_failure", EventKind::spring_failure);
  py::enum_<BondState>(m, "BondState", py::arithmetic())
      .value("spring_intact", kSpringIntact)
      .value("water_intact", kWaterIntact)
      .value("weak", kWeak);

  // Every field starts unset (NaN, None, or kUnsetSteps for a step count): the Model refuses
  // an unset value, naming it.
  m.attr("UNSET_STEPS") = kUnsetSteps;
  py::enum_<FailureLaw>(m, "FailureLaw")
      .value("brittle", FailureLaw::brittle)
      .value("softening", FailureLaw::softening);
  py::class_<ModelParameters>(m, "ModelParameters")
      .def(py::init<>())
      .def_readwrite("k_n", &ModelParameters::k_n)
      .def_readwrite("k_s", &ModelParameters::k_s)
      .def_readwrite("density", &ModelParameters::density)
      .def_readwrite("damping", &ModelParameters::damping)
      .def_readwrite("dt", &ModelParameters::dt)
      .def_readwrite("dt_safety", &ModelParameters::dt_safety)
      .def_readwrite("water_bonds", &ModelParameters::water_bonds)
      .def_readwrite("air_entry_strain", &ModelParameters::air_entry_strain)
      .def_readwrite("weak_factor", &ModelParameters::weak_factor)
      .def_readwrite("spring_failure", &ModelParameters::spring_failure)
      .def_readwrite("failure_strain", &ModelParameters::failure_strain)
      .def_readwrite("failure_law", &ModelParameters::failure_law)
      .def_readwrite("softening_strain", &ModelParameters::softening_strain)
      .def_readwrite("drying", &ModelParameters::drying)
      .def_readwrite("drying_duration", &ModelParameters::drying_duration)
      .def_readwrite("drying_steps", &ModelParameters::drying_steps)
      .def_readwrite("relax_duration", &ModelParameters::relax_duration)
      .def_readwrite("relax_steps", &ModelParameters::relax_steps)
      .def_readwrite("hold_duration", &ModelParameters::hold_duration);

  py::enum_<EvaporationLaw>(m, "EvaporationLaw")
      .value("constant", EvaporationLaw::constant)
      .value("linear", EvaporationLaw::linear);
  py::class_<MoistureParameters>(m, "MoistureParameters")
      .def(py::init<>())
      .def_readwrite("diffusivity", &MoistureParameters::diffusivity)
      .def_readwrite("evaporation_rate", &MoistureParameters::evaporation_rate)
      .def_readwrite("law", &MoistureParameters::law)
      .def_readwrite("water_per_solid", &MoistureParameters::water_per_solid)
      .def_readwrite("duration", &MoistureParameters::duration)
      .def_readwrite("updates", &MoistureParameters::updates)
      .def_readwrite("crack_faces", &MoistureParameters::crack_faces);

  py::class_<RetentionCurve>(m, "RetentionCurve")
      .def(py::init<>())
      .def_readwrite("residual_water", &RetentionCurve::residual_water)
      .def_readwrite("saturated_water", &RetentionCurve::saturated_water)
      .def_readwrite("n", &RetentionCurve::n)
      .def_readwrite("median_strain", &RetentionCurve::median_strain)
      .def("validate", &RetentionCurve::validate)
      .def("effective_saturation", &RetentionCurve::effective_saturation, py::arg("w"))
      .def("suction_strain", &RetentionCurve::suction_strain, py::arg("w"));

  py::class_<Model>(m, "Model")
      .def(py::init([](const Lattice& L, const ModelParameters& p, const Restraints& r,
                       py::array_t<std::int32_t> weak) {
             return new Model(L, p, r, to_vector<std::int32_t>(weak)); }),
           py::arg("lattice"), py::arg("params"), py::arg("restraints"), py::arg("weak_bonds"))
      .def("advance", &Model::advance, py::arg("steps"), py::call_guard<py::gil_scoped_release>(),
           "Advance n explicit steps with the GIL released")
      .def("compute_forces", [](const Model& M) {
        std::vector<double> f[3];
        { py::gil_scoped_release rel; M.compute_forces(f); }
        py::array_t<double> a({static_cast<py::ssize_t>(M.n_particles()), static_cast<py::ssize_t>(M.dim())});
        auto r = a.mutable_unchecked<2>();
        for (std::size_t p = 0; p < M.n_particles(); ++p)
          for (int c = 0; c < M.dim(); ++c) r(p, c) = f[c][p];
        return a; })
      .def("elastic_energy", &Model::elastic_energy)
      .def("kinetic_energy", &Model::kinetic_energy)
      .def("dissipated_energy", &Model::dissipated_energy,
           "Energy dissipated by softening springs so far [J] (0 under the brittle law)")
      .def_property_readonly("max_elongation", [](py::object self) {
        // Writable as positions are: a test may seed damage (softening law; empty otherwise).
        return view(const_cast<std::vector<double>&>(self.cast<Model&>().max_elongation()), self, true); })
      .def("particle_stress", [](const Model& M, int p) {
        auto s = M.particle_stress(p);
        py::array_t<double> a({3, 3});
        std::copy(s.begin(), s.end(), a.mutable_data());
        return a; }, py::arg("particle"))
      .def("omega_max_squared", &Model::omega_max_squared, py::arg("iterations") = 200)
      .def("stable_dt", &Model::stable_dt)
      .def("set_threads", &Model::set_threads, py::arg("n"))
      .def_property_readonly("threads", &Model::threads)
      .def("last_thread_ids", &Model::last_thread_ids)
      .def("position", [](py::object self, int c) {
        Model& M = self.cast<Model&>();
        if (c < 0 || c >= M.dim()) throw InvalidParameter("component must be 0.." + std::to_string(M.dim() - 1));
        return view(M.position(c), self, true); }, py::arg("component"))
      .def("velocity", [](py::object self, int c) {
        Model& M = self.cast<Model&>();
        if (c < 0 || c >= M.dim()) throw InvalidParameter("component must be 0.." + std::to_string(M.dim() - 1));
        return view(M.velocity(c), self, true); }, py::arg("component"))
      .def("reference_position", [](py::object self, int c) {
        Model& M = self.cast<Model&>();
        if (c < 0 || c >= M.dim()) throw InvalidParameter("component must be 0.." + std::to_string(M.dim() - 1));
        return view(const_cast<std::vector<double>&>(M.reference_position(c)), self); }, py::arg("component"))
      .def_property_readonly("bond_i", [](py::object self) { return view(const_cast<std::vector<std::int32_t>&>(self.cast<Model&>().bonds().i), self); })
      .def_property_readonly("bond_j", [](py::object self) { return view(const_cast<std::vector<std::int32_t>&>(self.cast<Model&>().bonds().j), self); })
      .def_property_readonly("bond_l0", [](py::object self) { return view(const_cast<std::vector<double>&>(self.cast<Model&>().bonds().l0), self); })
      .def_property_readonly("bond_state", [](py::object self) { return view(const_cast<std::vector<std::uint8_t>&>(self.cast<Model&>().bonds().state), self); })
      .def("events", [](const Model& M) {
        const auto& ev = M.events();
        const auto n = static_cast<py::ssize_t>(ev.size());
        py::array_t<std::int64_t> step(n); py::array_t<double> t(n), w(n);
        py::array_t<std::int32_t> bond(n); py::array_t<std::int8_t> kind(n);
        for (py::ssize_t k = 0; k < n; ++k) {
          step.mutable_data()[k] = ev[k].step; t.mutable_data()[k] = ev[k].t;
          w.mutable_data()[k] = ev[k].w; bond.mutable_data()[k] = ev[k].bond;
          kind.mutable_data()[k] = static_cast<std::int8_t>(ev[k].kind);
        }
        py::dict d; d["step"] = step; d["t"] = t; d["w"] = w; d["bond"] = bond; d["kind"] = kind;
        return d; })
      .def_property_readonly("dim", &Model::dim)
      .def_property_readonly("step", &Model::step)
      .def_property_readonly("time", &Model::time)
      .def_property_readonly("drying_time", &Model::drying_time)
      .def_property_readonly("held_steps", &Model::held_steps)
      .def_property_readonly("dt", &Model::dt)
      .def_property_readonly("drying_steps", &Model::drying_steps)
      .def_property_readonly("relax_steps", &Model::relax_steps)
      .def_property_readonly("hold_steps", &Model::hold_steps)
      .def_property_readonly("parameters", &Model::parameters)
      .def_property_readonly("particle_mass", &Model::particle_mass)
      .def_property_readonly("cell_volume", &Model::cell_volume)
      .def_property_readonly("n_particles", &Model::n_particles)
      .def_property_readonly("n_bonds", &Model::n_bonds)
      .def("count_broken_springs", &Model::count_broken_springs)
      .def("count_failed_water_bonds", &Model::count_failed_water_bonds)
      .def("bytes", &Model::bytes)
      .def_property_readonly("laws", &Model::laws)
      .def("set_moisture", [](Model& M, const MoistureParameters& p, py::array_t<double> volume,
                              py::array_t<double> area) {
             M.set_moisture(p, to_vector<double>(volume), to_vector<double>(area)); },
           py::arg("params"), py::arg("volume"), py::arg("exposed_area"))
      .def("set_air_entry", [](Model& M, py::array_t<double> s) { M.set_air_entry(to_vector<double>(s)); },
           py::arg("strain"))
      .def("set_suction_curve", &Model::set_suction_curve, py::arg("curve"))
      .def("particle_suction", [](const Model& M) {
        const auto& e = M.particle_suction(); return py::array_t<double>(e.size(), e.data()); })
      .def_property_readonly("has_moisture", &Model::has_moisture)
      .def("water_content", [](const Model& M) {
        const auto w = M.water_content(); return py::array_t<double>(w.size(), w.data()); })
      .def("particle_shrinkage", [](const Model& M) {
        const auto& e = M.particle_shrinkage(); return py::array_t<double>(e.size(), e.data()); })
      .def("air_entry_strains", [](const Model& M) {
        const auto& e = M.air_entry_strains(); return py::array_t<double>(e.size(), e.data()); })
      .def("evaporated_water", [](const Model& M) { return M.moisture() ? M.moisture()->evaporated() : 0.0; },
           "surface flux integrated so far, as sum V_i dw_i [m^3] (0 without a field)")
      .def("water_volume", [](const Model& M) { return M.moisture() ? M.moisture()->water_volume() : 0.0; },
           "sum V_i w_i of the field's last solved state [m^3] (0 without a field)")
      .def("exposed_area", [](const Model& M) {
        if (!M.moisture()) return py::array_t<double>(0);
        const auto& a = M.moisture()->exposed_area(); return py::array_t<double>(a.size(), a.data()); });
}
