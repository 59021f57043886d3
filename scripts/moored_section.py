#!/usr/bin/env python3
"""A floating body's response to regular waves, against the incident wave it meets.

Usage: moored_section.py OUT BODY FROM TO [T [DEPTH]]   (BODY `-`: a run without a body; only
the gauges' amplitudes)

Over FROM..TO (s) of the run in OUT (T the wave period, default 1.158 s; DEPTH the still-water
depth, default 1.0 m):
- every elevation gauge of `probes.csv` (columns `eta_X`, X its position in m) and the body's
  sway, heave and roll in `bodies.csv` are fitted with their first harmonic by least squares
  (scripts/wave_analysis.py);
- the gauges upstream of the body (more than 0.5 m before its mean `x`) give the incident and
  reflected waves (Mansard & Funke 1980), with `k` from the linear dispersion relation;
- it prints the incident amplitude `A_I`, the reflection coefficient `|A_R| / |A_I|`, and the
  body's heave over `A_I`, its roll over `k A_I`, and its roll in degrees for a wave of height
  0.024 m (scaled by `0.012 / A_I`, the height of the experiment it is compared with), and the
  first harmonics of the fluid's force and moment on it over `A_I` (for a body held fixed, the
  wave's exciting force).
"""
import math
import sys

from wave_analysis import first_harmonic, incident, wavenumber, window

def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, body, lo, hi = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    period = float(sys.argv[5]) if len(sys.argv) > 5 else 1.158
    depth = float(sys.argv[6]) if len(sys.argv) > 6 else 1.0
    omega = 2 * math.pi / period
    k = wavenumber(omega, depth)

    if body == "-":
        probes = window(f"{out}/probes.csv", lo, hi)
        t = [float(r["time"]) for r in probes]
        print(f"window {lo:g}..{hi:g} s, T = {period:g} s: first-harmonic amplitude (m) at each gauge")
        for c in (c for c in probes[0] if c.startswith("eta_")):
            print(f"  {c}: {abs(first_harmonic(t, [float(r[c]) for r in probes], omega)):.5f}")
        return
    bodies = window(f"{out}/bodies.csv", lo, hi)
    tb = [float(r["time"]) for r in bodies]
    x_body = sum(float(r[f"{body}.x"]) for r in bodies) / len(bodies)
    motion = {
        name: abs(first_harmonic(tb, [float(r[f"{body}.{col}"]) for r in bodies], omega))
        for name, col in (("sway", "x"), ("heave", "z"), ("roll", "angle"), ("fx", "fx"), ("fz", "fz"),
                          ("moment", "moment"))
    }

    amp_i, refl, amps, xs = incident(out, lo, hi, omega, k, x_body - 0.5)

    print(f"window {lo:g}..{hi:g} s, T = {period:g} s, k = {k:.4f} rad/m (depth {depth:g} m)")
    print("gauge amplitudes (m): " + ", ".join(f"{c} {a:.5f}" for c, a in amps.items()))
    print(f"incident amplitude A_I = {amp_i:.5f} m, reflection |A_R|/|A_I| = {refl:.3f}"
          f" (gauges at {', '.join(f'{x:g}' for x in xs)} m)")
    print(f"sway amplitude {motion['sway']:.5f} m, sway/A_I = {motion['sway'] / amp_i:.3f}")
    print(f"heave amplitude {motion['heave']:.5f} m, heave/A_I = {motion['heave'] / amp_i:.3f}")
    roll_deg = math.degrees(motion["roll"])
    print(f"roll amplitude {roll_deg:.3f} deg, roll/(k A_I) = {motion['roll'] / (k * amp_i):.3f},"
          f" at A = 0.012 m: {roll_deg * 0.012 / amp_i:.3f} deg")
    print(f"fluid force on the body: horizontal {motion['fx']:.2f} N/m, vertical {motion['fz']:.2f} N/m,"
          f" moment {motion['moment']:.3f} N m/m")
    print(f"fluid force on the body per A_I: horizontal {motion['fx'] / amp_i:.0f} N/m^2, vertical"
          f" {motion['fz'] / amp_i:.0f} N/m^2, moment {motion['moment'] / amp_i:.0f} N/m")


if __name__ == "__main__":
    main()
