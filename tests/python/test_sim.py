"""Sim from Python: trim, events, presets, JSON profiles, stepping, the
state, the observation and the property paths, and errors carrying the
library's messages."""

import math
import unittest

import numpy as np

import f16damage as f16

TRIM = dict(altitude_m=3000.0, airspeed_mps=150.0)


class SimTest(unittest.TestCase):
    def setUp(self):
        self.sim = f16.Sim(dt_s=0.01, physics="seed")
        self.trim = self.sim.trim(**TRIM)

    def tearDown(self):
        self.sim.close()

    def test_trim_is_steady_level_flight(self):
        # a trim is an equilibrium: one second later alpha, airspeed and
        # altitude have not moved beyond what the residual allows
        self.assertLess(self.trim["residual"], 1e-6)
        s0 = self.sim.state
        self.assertAlmostEqual(s0["airspeed_mps"], 150.0, places=9)
        self.assertAlmostEqual(s0["altitude_m"], 3000.0, places=9)
        self.sim.step(100)
        s1 = self.sim.state
        self.assertAlmostEqual(self.sim.time, 1.0, places=12)
        self.assertEqual(self.sim.step_count, 100)
        self.assertLess(abs(s1["alpha_rad"] - s0["alpha_rad"]), 1e-6)
        self.assertLess(abs(s1["altitude_m"] - s0["altitude_m"]), 1e-3)

    def test_a_scheduled_event_fires_in_its_step(self):
        self.sim.schedule(0.5, f16.section_loss(section="left_tip", fraction=0.75, label="tip"))
        self.assertEqual(self.sim.profile()[0]["label"], "tip")
        self.sim.step(49)
        self.assertEqual(self.sim.section_loss("left_tip"), 0.0)
        self.sim.step(1)  # the window (0.49, 0.50] holds t = 0.5
        self.assertEqual(self.sim.section_loss("left_tip"), 0.75)
        self.assertEqual(self.sim.events_fired, 1)
        obs = self.sim.observation()
        self.assertEqual(obs.shape, (self.sim.observation_size,))
        self.assertEqual(obs[17 + self.sim.sections.index("left_tip")], 0.75)
        self.assertEqual(obs[-1], 1.0)  # the engine untouched

    def test_presets_and_json_profiles_round_trip(self):
        names = f16.presets()
        for name in ("WING_STRIKE_LEFT_TIP", "ENGINE_FLAMEOUT", "BIRDSTRIKE_COMPOUND"):
            self.assertIn(name, names)
        self.sim.load_preset("BIRDSTRIKE_COMPOUND")
        text = self.sim.profile_json()
        events = self.sim.profile()
        self.assertEqual([e["type"] for e in events], ["section_loss", "engine_failure"])
        other = f16.Sim()
        other.load_profile_json(text)
        self.assertEqual(other.profile(), events)
        self.assertEqual(other.profile_json(), text)
        self.sim.run_until(6.0)  # its events at 5 s
        self.assertAlmostEqual(self.sim.engine()["thrust_factor"], 0.3)
        self.assertAlmostEqual(self.sim.get("damage/section/right_mid/loss"), 0.2)

    def test_every_event_type_through_the_c_struct(self):
        evs = [f16.section_loss(section="right_tip", fraction=0.5, t=1.0),
               f16.control_failure(surface="rudder", mode="jam", position_rad=0.05, t=1.5),
               f16.engine_failure(thrust_factor=0.4, hard=False, t=2.0),
               f16.structural_change(mass_delta_kg=-100.0, cg_shift_m=(0.01, 0.02, 0.0),
                                     inertia_delta_kgm2=(-10, -20, -30, 0, 0, 0), t=2.5)]
        for e in evs:
            self.sim.schedule(e)
        got = self.sim.profile()
        for e, g in zip(evs, got):
            for key, value in e.items():
                self.assertEqual(g[key], list(value) if isinstance(value, tuple) else value, key)
        m0 = self.sim.mass_properties()["mass_kg"]
        self.sim.step(300)
        self.assertEqual(self.sim.surface_mode("rudder"), "jam")
        self.assertEqual(self.sim.effective_controls["rudder_rad"], 0.05)
        # mass = base + sum (1 - f_s) m_s - healthy sum + dm: half the tip and 100 kg gone
        tip = self.sim.section("right_tip")["mass_kg"]
        self.assertAlmostEqual(self.sim.mass_properties()["mass_kg"], m0 - 0.5 * tip - 100.0,
                               places=9)

    def test_random_profiles_are_reproducible(self):
        a, b = f16.Sim(), f16.Sim()
        a.random_profile(seed=11, events_min=2, events_max=4, types=["section_loss"])
        b.random_profile(seed=11, events_min=2, events_max=4, types=["section_loss"])
        self.assertEqual(a.profile_json(), b.profile_json())
        self.assertTrue(all(e["type"] == "section_loss" for e in a.profile()))
        b.random_profile(seed=12)
        self.assertNotEqual(a.profile_json(), b.profile_json())

    def test_properties(self):
        s = self.sim.state
        self.assertEqual(self.sim.get("aero/alpha-rad"), s["alpha_rad"])
        self.assertEqual(self.sim.get("position/h-m"), s["altitude_m"])
        self.assertAlmostEqual(self.sim.get("inertia/mass-kg"), 9295.48, delta=0.01)
        self.sim.set("fcs/aileron-cmd-rad", 0.1)
        self.assertEqual(self.sim.controls["aileron_rad"], 0.1)
        self.sim.set("fcs/elevator-cmd-rad", -0.02)
        self.assertEqual(self.sim.get("fcs/stab-left-cmd-rad"), -0.02)
        self.sim.step(20)
        self.assertGreater(self.sim.get("propulsion/thrust-N"), 0.0)
        paths = [p[0] for p in self.sim.properties()]
        self.assertIn("damage/section/left_tip/loss", paths)
        self.assertIn("damage/surface/rudder/mode", paths)
        with self.assertRaisesRegex(f16.UnknownNameError, "unknown property 'aero/alpha'"):
            self.sim.get("aero/alpha")
        with self.assertRaisesRegex(f16.InvalidArgumentError,
                                    "property 'velocities/mach' is read-only"):
            self.sim.set("velocities/mach", 0.5)
        # a section's loss is writable: applied now, as an event
        self.sim.set("damage/section/right_tip/loss", 0.4)
        self.assertEqual(self.sim.section_loss("right_tip"), 0.4)
        self.assertEqual(self.sim.get("damage/section/right_tip/loss"), 0.4)
        self.assertEqual(self.sim.events_fired, 1)

    def test_errors_carry_the_library_message(self):
        with self.assertRaisesRegex(f16.InvalidArgumentError,
                                    "state field 'airspeed_mps' must be > 0"):
            self.sim.set_state(airspeed_mps=-1.0)
        with self.assertRaisesRegex(ValueError, "alpha_rad is not finite"):
            self.sim.set_state(alpha_rad=math.nan)
        with self.assertRaisesRegex(f16.InvalidArgumentError, "throttle.*outside"):
            self.sim.set_controls(throttle=1.5)
        # 100 m/s at 15 km needs about 2.8 times the maximum thrust (test_sim.c)
        with self.assertRaisesRegex(f16.TrimError, "throttle"):
            self.sim.trim(altitude_m=15000.0, airspeed_mps=100.0)
        with self.assertRaisesRegex(f16.UnknownNameError, "unknown section 'nose'"):
            self.sim.schedule(1.0, f16.section_loss(section="nose"))
        with self.assertRaisesRegex(ValueError, "physics must be one of"):
            f16.Sim(physics="other")
        with self.assertRaisesRegex(f16.ParseError, "p.json"):
            self.sim.load_profile_json("{\"events\": 3}", source_name="p.json")
        with self.assertRaisesRegex(f16.FileError, "no_such_file.json"):
            self.sim.load_profile("no_such_file.json")
        out = np.zeros(5)
        with self.assertRaisesRegex(ValueError, "shape"):
            self.sim.observation(out)

    def test_envelope_stop(self):
        sim = f16.Sim(envelope={"policy": "stop", "altitude_min_m": 2999.0})
        sim.trim(**TRIM)
        sim.set_controls(stab_left_rad=0.1, stab_right_rad=0.1)  # nose down
        with self.assertRaisesRegex(f16.EnvelopeError, "altitude"):
            sim.step(1000)
        self.assertGreaterEqual(sim.state["altitude_m"], 2999.0)  # the last state inside
        stop = sim.last_stop()
        self.assertEqual(stop["status"], f16.EnvelopeError.status)
        self.assertEqual(stop["quantity"], "altitude_m")
        self.assertEqual(stop["last_state"], sim.state)
        self.assertAlmostEqual(stop["time_s"], sim.time)

    def test_ground_impact(self):
        # a trimmed steady descent at gamma = -0.1 rad from 40 m: the sink
        # rate is V sin(gamma) = 150 sin(-0.1) = -14.975 m/s, so the ground
        # is reached after about 40 / 14.975 = 2.67 s
        for ground in ("stop", "continue"):
            sim = f16.Sim(ground=ground)
            sim.trim(altitude_m=40.0, airspeed_mps=150.0, gamma_rad=-0.1)
            if ground == "continue":  # flies on below the ground
                sim.step(400)
                self.assertLess(sim.state["altitude_m"], -10.0)
                self.assertEqual(sim.last_stop()["status"], 0)
                sim.close()
                continue
            with self.assertRaises(f16.GroundImpactError):
                sim.step(400)
            stop = sim.last_stop()
            self.assertEqual(stop["status"], f16.GroundImpactError.status)
            self.assertEqual(stop["quantity"], "altitude_m")
            self.assertLessEqual(sim.state["altitude_m"], 0.0)  # the step's end is kept
            # the crossing lies inside the last step, near 40 / 14.975 s
            self.assertLessEqual(stop["impact_time_s"], sim.time)
            self.assertGreater(stop["impact_time_s"], sim.time - 0.01)
            self.assertAlmostEqual(stop["impact_time_s"], 40.0 / (150.0 * math.sin(0.1)),
                                   delta=0.05)
            self.assertAlmostEqual(stop["impact_vertical_mps"], -150.0 * math.sin(0.1),
                                   delta=0.15)
            sim.close()


if __name__ == "__main__":
    unittest.main()
