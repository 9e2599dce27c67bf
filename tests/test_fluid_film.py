"""Short journal bearings: the closed forms against a numerical integral of the film pressure, their
limits, and the stability threshold of a Jeffcott rotor on two of them against an independent eigenproblem."""
import numpy as np
import pytest
from scipy import integrate, linalg, optimize

import rotorlab as rl
from rotorlab.modal import unbalance_force_amplitudes
from rotorlab.fluid_film import (FluidFilmBearing, ShortJournalBearing, attitude_angle, bearing_loads,
                                 dimensionless_coefficients, modified_sommerfeld_number, on_fluid_film_bearings)

FILM = dict(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02)
BEARING = ShortJournalBearing(load=171.5, **FILM)
THETA = np.linspace(0.0, 2.0 * np.pi, 40001)


def film_force(b, speed, x, y, vx, vy):
    """Force of the film on the journal by integrating the short-bearing pressure (pi-film) numerically.

    Reynolds, short bearing: d/dz(h^3 dp/dz) = 6 eta Omega dh/dtheta + 12 eta dh/dt, p = 0 at z = +-L/2,
    negative pressures set to zero; h = c - x cos(theta) - y sin(theta)."""
    c, L, R, eta = b.radial_clearance, b.length, b.diameter / 2, b.viscosity
    cos, sin = np.cos(THETA), np.sin(THETA)
    h = c - x * cos - y * sin
    p = np.maximum(-(eta * L**3 / (2 * h**3)) * (speed * (x * sin - y * cos) + 2 * (-vx * cos - vy * sin)), 0.0)
    return -R * np.array([integrate.trapezoid(p * cos, THETA), integrate.trapezoid(p * sin, THETA)])


@pytest.mark.parametrize("speed", [150.0, 800.0, 4000.0])
def test_closed_forms_match_the_integrated_pressure(speed):
    b = BEARING
    x0, y0 = b.journal_position(speed)
    # equilibrium: the film carries the load (along +y on the journal)
    assert np.allclose(film_force(b, speed, x0, y0, 0, 0), [0.0, b.load], atol=1e-5 * b.load)
    K, C = b.coefficients(speed)
    d = 1e-5 * b.radial_clearance
    K_num, C_num = np.zeros((2, 2)), np.zeros((2, 2))
    for j in range(2):
        e = d * np.eye(2)[j]
        K_num[:, j] = -(film_force(b, speed, x0 + e[0], y0 + e[1], 0, 0)
                        - film_force(b, speed, x0 - e[0], y0 - e[1], 0, 0)) / (2 * d)
        v = d * speed * np.eye(2)[j]
        C_num[:, j] = -(film_force(b, speed, x0, y0, *v) - film_force(b, speed, x0, y0, *(-v))) / (2 * d * speed)
    assert np.allclose(K, K_num, rtol=2e-5, atol=2e-5 * np.abs(K).max())
    assert np.allclose(C, C_num, rtol=2e-5, atol=2e-5 * np.abs(C).max())


def test_eccentricity_inverts_the_load_relation_and_the_quartic():
    for speed in (50.0, 500.0, 5000.0):
        e = BEARING.eccentricity_ratio(speed)
        S_s = BEARING.modified_sommerfeld_number(speed)
        assert modified_sommerfeld_number(e) == pytest.approx(S_s, rel=1e-12)
        # the same relation as a quartic in eps^2 (Friswell et al. 2010): a root of it
        e2 = e * e
        quartic = e2**4 - 4 * e2**3 + (6 - S_s**2 * (16 - np.pi**2)) * e2**2 - (4 + np.pi**2 * S_s**2) * e2 + 1
        assert abs(quartic) < 1e-10
    # the modified number is pi (L/D)^2 times the classical one
    assert BEARING.modified_sommerfeld_number(700.0) == pytest.approx(
        np.pi * 0.25 * BEARING.sommerfeld_number(700.0), rel=1e-14)


def test_light_load_limits():
    """eps -> 0: the film is a pure cross-coupled spring and an isotropic damper with K_xy / C_xx = Omega / 2."""
    e = 1e-6
    a, b = dimensionless_coefficients(e)
    assert np.allclose(a * e, [[0.0, 1.0], [-1.0, 0.0]], atol=1e-5)
    assert np.allclose(b * e, [[2.0, 0.0], [0.0, 2.0]], atol=1e-5)
    assert a[0, 0] == pytest.approx(8 / np.pi, rel=1e-5) and a[1, 1] == pytest.approx(4 / np.pi, rel=1e-5)
    assert b[0, 1] == pytest.approx(-8 / np.pi, rel=1e-5)
    assert attitude_angle(e) == pytest.approx(np.pi / 2, abs=1e-5)
    # dimensional: at a light load C_xx -> pi eta R L^3 / (2 c^3), the short bearing's squeeze damping
    light = ShortJournalBearing(load=1e-3, **FILM)
    K, C = light.coefficients(1000.0)
    R, L, c, eta = 0.02, 0.02, 5e-5, 0.02
    assert C[0, 0] == pytest.approx(np.pi * eta * R * L**3 / (2 * c**3), rel=1e-4)
    assert K[0, 1] / C[0, 0] == pytest.approx(1000.0 / 2, rel=1e-4)


def test_heavy_load_stiffens():
    a_lo, _ = dimensionless_coefficients(0.3)
    a_hi, _ = dimensionless_coefficients(0.9)
    assert a_hi[1, 1] > a_lo[1, 1] > 0


def test_bad_input():
    with pytest.raises(ValueError, match="radial_clearance"):
        ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=0.01, viscosity=0.02, load=1.0)
    with pytest.raises(ValueError, match="speed"):
        BEARING.coefficients(0.0)
    with pytest.raises(ValueError, match="eccentricity_ratio"):
        dimensionless_coefficients(1.0)
    with pytest.raises(ValueError, match="film"):
        FluidFilmBearing(node=1, film=2.5e6)
    with pytest.raises(ValueError, match="speed"):
        rl.modal(on_fluid_film_bearings(rl.paper_rotor("table1"), **FILM), 0.0)


def test_rotor_on_fluid_film_bearings_assembles_the_coefficients():
    base = rl.paper_rotor("table1")
    r = on_fluid_film_bearings(base, **FILM)
    assert np.allclose(bearing_loads(base).sum(), 35.0 * 9.8)
    K = r.stiffness_matrix(900.0)
    i = [r.dofs.index("bearing2", "x"), r.dofs.index("bearing2", "y")]
    Kb, Cb = r.fluid_film_bearings[1].coefficients(900.0)
    assert np.allclose(K[np.ix_(i, i)] - r.K_shaft[np.ix_(i, i)], Kb)
    assert np.allclose(r.damping_matrix(900.0) - (r.C - 900.0 * r.G), r.fluid_film_matrices(900.0)[1])
    assert not np.allclose(K, K.T)
    # the solvers' contract: the equations at a point carry the film too
    eom = r.equations_at(rl.OperatingPoint.build(r, 900.0))
    assert np.allclose(eom.K, K) and np.allclose(eom.C, r.damping_matrix(900.0))
    # the unbalance response solves with the speed's coefficients
    resp = rl.unbalance_response(r, [900.0], eccentricity=1e-5)
    D = K - 900.0**2 * r.M + 1j * 900.0 * r.damping_matrix(900.0)
    F = unbalance_force_amplitudes(resp.rotor, 900.0)
    assert np.allclose(D @ resp.amplitudes[0], F)


def jeffcott_on_films(disc_mass=10.0, span=0.5, radius=0.02):
    """A disc at mid-span of a nearly massless shaft on two short bearings (rotorlab's FE model)."""
    half = rl.ShaftElement(length=span / 2, outer_radius=radius, density=1e-3)
    base = rl.Rotor(elements=(half, half), discs=(rl.Disc(node=2, mass=disc_mass, diametral_inertia=1e-3,
                                                            polar_inertia=2e-3),),
                    linear_bearings=(rl.LinearBearing(1, 1e7), rl.LinearBearing(3, 1e7)), damping_ratios=(0.0, 0.0))
    return base, on_fluid_film_bearings(base, **FILM)


def growth_rate_fe(rotor, speed):
    return float(np.max(rl.modal(rotor, speed).eigenvalues.real))


def growth_rate_independent(disc_mass, k_shaft, film, speed):
    """Jeffcott rotor with massless journals: m x_d'' + k (x_d - x_j) = 0, (k/2)(x_d - x_j) = K x_j + C x_j'."""
    K, C = film.coefficients(speed)
    Ci = np.linalg.inv(C)
    I, Z = np.eye(2), np.zeros((2, 2))
    A = np.block([[Z, I, Z],
                  [-k_shaft / disc_mass * I, Z, k_shaft / disc_mass * I],
                  [Ci * k_shaft / 2, Z, -Ci @ (k_shaft / 2 * I + K)]])
    return float(np.max(linalg.eigvals(A).real))


def test_jeffcott_stability_threshold_against_an_independent_eigenproblem():
    m, span, radius = 10.0, 0.5, 0.02
    base, r = jeffcott_on_films(m, span, radius)
    EI = 209e9 * np.pi * radius**4 / 4
    k_shaft = 48 * EI / span**3
    film = r.fluid_film_bearings[0].film
    assert film.load == pytest.approx(m * 9.8 / 2, rel=1e-9)
    onset_fe = optimize.brentq(lambda w: growth_rate_fe(r, w), 200.0, 3000.0, xtol=1e-6)
    onset_ind = optimize.brentq(lambda w: growth_rate_independent(m, k_shaft, film, w), 200.0, 3000.0, xtol=1e-6)
    assert onset_fe == pytest.approx(onset_ind, rel=2e-3)
    # the whirl at the onset is forward, near half the speed (oil whirl)
    modes = rl.modal(r, onset_fe)
    k = int(np.argmax(modes.eigenvalues.real))
    assert modes.whirl[k] == "FW"
    assert modes.frequencies_hz[k] * 2 * np.pi / onset_fe == pytest.approx(0.5, abs=0.05)


@pytest.mark.parametrize("speed", [150.0, 800.0, 4000.0])
def test_film_force_reference_balances_the_load_and_differentiates_to_the_coefficients(speed):
    # ShortJournalBearing.film_force, the package's readable reference, against the closed forms
    b = BEARING
    x0, y0 = b.journal_position(speed)
    assert np.allclose(b.film_force(speed, x0, y0), [0.0, b.load], atol=1e-5 * b.load)
    assert np.allclose(b.film_force(speed, x0, y0, 1e-4, -2e-4), film_force(b, speed, x0, y0, 1e-4, -2e-4),
                       rtol=1e-12, atol=1e-9 * b.load)
    K, C = b.coefficients(speed)
    d = 1e-5 * b.radial_clearance
    K_num = np.column_stack([-(b.film_force(speed, x0 + e[0], y0 + e[1]) - b.film_force(speed, x0 - e[0], y0 - e[1]))
                             / (2 * d) for e in d * np.eye(2)])
    C_num = np.column_stack([-(b.film_force(speed, x0, y0, *v) - b.film_force(speed, x0, y0, *(-v))) / (2 * d * speed)
                             for v in d * speed * np.eye(2)])
    assert np.allclose(K, K_num, rtol=2e-5, atol=2e-5 * np.abs(K).max())
    assert np.allclose(C, C_num, rtol=2e-5, atol=2e-5 * np.abs(C).max())


def test_film_force_bad_input():
    for kw, word in ((dict(x=1e-4, y=0.0), "clearance"), (dict(x=float("nan"), y=0.0), "x"),
                     (dict(x=0.0, y=0.0, n_points=10), "n_points")):
        with pytest.raises(ValueError, match=word):
            BEARING.film_force(800.0, **kw)


def test_jeffcott_on_films_eigenvalues_give_the_finite_element_onset():
    from rotorlab.fluid_film import jeffcott_on_films_eigenvalues
    m, span, radius = 10.0, 0.5, 0.02
    base, r = jeffcott_on_films(m, span, radius)
    k_shaft = 48 * 209e9 * np.pi * radius**4 / 4 / span**3
    film = r.fluid_film_bearings[0].film
    lam = jeffcott_on_films_eigenvalues(film, 1000.0, shaft_stiffness=k_shaft, disc_mass=m)
    assert lam.shape == (6,) and np.all(np.diff(lam.real) <= 0)
    assert lam[0].real == growth_rate_independent(m, k_shaft, film, 1000.0)
    growth = lambda w: float(jeffcott_on_films_eigenvalues(film, w, shaft_stiffness=k_shaft, disc_mass=m)[0].real)
    onset = optimize.brentq(growth, 200.0, 3000.0, xtol=1e-6)
    onset_fe = optimize.brentq(lambda w: growth_rate_fe(r, w), 200.0, 3000.0, xtol=1e-6)
    assert onset == pytest.approx(onset_fe, rel=2e-3)
    with pytest.raises(ValueError, match="shaft_stiffness"):
        jeffcott_on_films_eigenvalues(film, 1000.0, shaft_stiffness=-1.0, disc_mass=m)
    with pytest.raises(ValueError, match="bearing"):
        jeffcott_on_films_eigenvalues(r, 1000.0, shaft_stiffness=k_shaft, disc_mass=m)
