"""Text S6 (eqs. 49-51): rotations, Euler canonicalisation, the batched solver, ambiguity, amplitude, scale, solve."""
import numpy as np
import pytest

from beerepro.physics import rotations as rot
from beerepro.physics import tracking as tr

from .pose_reference import fit_orientations_loop

# a robot-like model [m]: body top, chamber corners, beam ends (not coplanar with the centroid)
BODY = np.array([[0, 0, 13], [4.85, 4.85, -4], [-4.85, 4.85, -4], [4.85, -4.85, -9.75], [-4.85, -4.85, -9.75],
                 [24.85, 0, -9.75], [-24.85, 0, -9.75], [0, 24.85, -9.75], [0, -24.85, -9.75]]) * 1e-3


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_rotation_order_is_yaw_pitch_roll():
    # eq. 50: R = R_psi R_theta R_phi
    for phi, th, psi in [(0.3, -0.7, 2.1), (-2.9, 1.2, -0.4)]:
        assert np.allclose(tr.rotation_matrix(phi, th, psi), rz(psi) @ ry(th) @ rx(phi))
    # hand-worked: yaw 90 deg takes x to y; pitch 90 deg takes x to -z; roll 90 deg takes y to z
    assert np.allclose(tr.rotation_matrix(0, 0, np.pi / 2) @ [1, 0, 0], [0, 1, 0])
    assert np.allclose(tr.rotation_matrix(0, np.pi / 2, 0) @ [1, 0, 0], [0, 0, -1])
    assert np.allclose(tr.rotation_matrix(np.pi / 2, 0, 0) @ [0, 1, 0], [0, 0, 1])


def test_rotation_derivatives_match_finite_differences():
    a = np.array([0.4, -0.9, 2.5])
    d = tr.rotation_derivatives(*a)
    h = 1e-6
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        fd = (tr.rotation_matrix(*(a + e)) - tr.rotation_matrix(*(a - e))) / (2 * h)
        assert np.allclose(d[k], fd, atol=1e-8), k


def test_euler_canonicalisation():
    # (phi, theta, psi) and (phi + pi, pi - theta, psi + pi) are the same rotation; report |theta| <= 90 deg
    a = (0.3, 2.0, -0.5)
    c = tr.canonical_euler(*a)
    assert np.allclose(c, [0.3 - np.pi, np.pi - 2.0, -0.5 + np.pi])
    assert np.allclose(tr.rotation_matrix(*c), tr.rotation_matrix(*a))
    assert np.allclose(tr.canonical_euler(0.3, 0.5, -0.5), [0.3, 0.5, -0.5])  # already canonical
    rng = np.random.default_rng(3)
    A = rng.uniform(-np.pi, np.pi, (500, 3))
    C = tr.canonical_euler(A[:, 0], A[:, 1], A[:, 2])
    assert np.all(np.abs(C[:, 1]) <= np.pi / 2 + 1e-12) and np.all(np.abs(C) <= np.pi + 1e-12)
    assert np.allclose(tr.rotation_matrix(*C.T), tr.rotation_matrix(*A.T))
    # the matrix -> Euler map returns the canonical triple
    assert np.allclose(tr.euler_from_matrix(tr.rotation_matrix(*A.T)), C)


def test_image_vectors_eq51_and_views():
    r = tr.image_vectors([[[110.0, 50.0]]], [[100.0, 60.0]], 2e-4)
    assert np.allclose(r, [[[2e-3, -2e-3]]])
    with pytest.raises(ValueError):
        tr.image_vectors([[[1.0, 2.0]]], [[0.0, 0.0]], 0.0)
    th = np.radians(7.0)
    # side view (u = x, v = -z): a pure pitch turns the body x axis in the image plane by theta
    assert np.allclose(tr.project([0, th, 0], [[1.0, 0, 0]], "side"), [[np.cos(th), np.sin(th)]])
    # paper view (rows 1-2 of R): the same pitch only foreshortens it
    assert np.allclose(tr.project([0, th, 0], [[1.0, 0, 0]], "paper"), [[np.cos(th), 0.0]])


def _random_case(rng, F, sigma, centroid_noise=False):
    A = rng.uniform(-np.pi, np.pi, (F, 3))  # the whole bounded range, not only canonical triples
    img = tr.project(A, BODY) + rng.normal(0, sigma, (F, len(BODY), 2))
    if centroid_noise:  # labelling noise on x_c shifts every r_i of a frame (eq. 51)
        img -= rng.normal(0, sigma, (F, 1, 2))
    return A, img


@pytest.mark.parametrize("centroid,cnoise", [("labelled", False), ("fitted", True)])
def test_random_rotations_recovered_within_predicted_error(centroid, cnoise):
    rng = np.random.default_rng(11)
    sigma = 3e-5
    A, img = _random_case(rng, 400, sigma, cnoise)
    fit = tr.fit_orientations(BODY, img, centroid=centroid)
    assert np.all(fit.status == "ok")
    truth = tr.canonical_euler(*A.T)
    d = tr.wrap_angle(fit.angles - truth)
    z = d / fit.stderr
    far = np.abs(np.abs(truth[:, 1]) - np.pi / 2) > np.radians(10)  # away from gimbal lock
    assert np.all(np.abs(z[far]) < 5.0)
    assert 0.8 < np.std(z[far]) < 1.25
    ang = np.degrees(tr.rotation_angle_between(tr.rotation_matrix(*A.T), tr.rotation_matrix(*fit.angles.T)))
    assert ang.max() < 0.5
    assert np.all(np.abs(fit.angles[:, 1]) <= np.pi / 2)


def test_fixed_centroid_underestimates_error_when_centroid_is_noisy():
    # eq. 51 literally: noise on the labelled centroid of an upright robot whose points lie mostly below its
    # centre of mass tilts the fit, and the residual-scaled errors do not include it; fitting x_c fixes both
    from beerepro.synthetic import pose as sp

    geo = sp.robot_geometry().set_index("point")
    S = geo.loc[list(sp.LABELLED), ["x_m", "y_m", "z_m"]].to_numpy()
    rng = np.random.default_rng(12)
    A = np.radians(np.column_stack([rng.normal(0, 3, 300), rng.normal(0, 3, 300), rng.uniform(-180, 180, 300)]))
    sigma = 2e-4
    img = tr.project(A, S) + rng.normal(0, sigma, (300, len(S), 2)) - rng.normal(0, sigma, (300, 1, 2))
    zs = {}
    for mode in ("labelled", "fitted"):
        fit = tr.fit_orientations(S, img, centroid=mode)
        zs[mode] = np.std(tr.wrap_angle(fit.angles - A)[:, :2] / fit.stderr[:, :2])
    assert zs["labelled"] > 1.5 and 0.8 < zs["fitted"] < 1.25


@pytest.mark.slow
def test_vectorised_agrees_with_per_frame_scipy_loop():
    rng = np.random.default_rng(5)
    A, img = _random_case(rng, 3, 5e-5)
    for loss in ("squares", "paper"):
        fit = tr.fit_orientations(BODY, img, loss=loss, n_spread=3)
        ref, cost = fit_orientations_loop(BODY, img, loss=loss, n_spread=3)
        assert np.all(fit.cost <= cost * (1 + 1e-4))
        assert np.abs(tr.wrap_angle(fit.angles - ref)).max() < 1e-3


def test_losses_agree_on_clean_data():
    A = np.array([[0.2, -0.4, 1.3], [2.8, 1.1, -2.0]])
    img = tr.project(A, BODY)
    for loss in ("squares", "paper"):
        fit = tr.fit_orientations(BODY, img, loss=loss, noise=1e-6)
        assert np.allclose(fit.angles, tr.canonical_euler(*A.T), atol=1e-6), loss
        assert np.all(fit.rms_residual < 1e-9)


def test_mirror_case_is_reported_as_ambiguous_with_both_solutions():
    # four beam ends in one plane with the centroid: an orthographic image cannot tell the Necker pair apart
    flat = np.array([[20, 0, 0], [-20, 0, 0], [0, 20, 0], [0, -14, 0.0]]) * 1e-3
    A = np.array([[0.1, 0.3, 0.5], [-0.25, -0.2, 1.0]])
    img = tr.project(A, flat) + np.random.default_rng(1).normal(0, 1e-5, (2, 4, 2))
    fit = tr.fit_orientations(flat, img, noise=1e-5)
    assert list(fit.status) == ["ambiguous", "ambiguous"]
    assert np.allclose(fit.rms_residual, fit.alt_rms_residual, rtol=1e-6)
    # both solutions reproduce the image, and one of them is the truth
    assert np.allclose(tr.project(fit.angles, flat), tr.project(fit.alt_angles, flat), atol=1e-9)
    truth = tr.canonical_euler(*A.T)
    err = np.minimum(np.abs(tr.wrap_angle(fit.angles - truth)).max(1),
                     np.abs(tr.wrap_angle(fit.alt_angles - truth)).max(1))
    assert np.all(err < np.radians(0.5))
    # the explicit Necker partner of a rotation gives the same image of coplanar points
    R = tr.rotation_matrix(*A.T)
    R2 = tr.necker_partner(R, flat, np.ones((2, 4), bool))
    assert np.allclose(np.einsum("ij,fjk,nk->fni", tr.VIEWS["paper"], R, flat),
                       np.einsum("ij,fjk,nk->fni", tr.VIEWS["paper"], R2, flat))
    # a well-conditioned 3-D model is not ambiguous
    img3 = tr.project(A, BODY) + np.random.default_rng(2).normal(0, 1e-5, (2, len(BODY), 2))
    assert list(tr.fit_orientations(BODY, img3, noise=1e-5).status) == ["ok", "ok"]


def test_collinear_points_are_degenerate_and_give_no_angle():
    line = np.array([[20, 0, 0], [-20, 0, 0], [10, 0, 0.0]]) * 1e-3
    img = tr.project(np.array([[0.1, 0.3, 0.5]]), line)
    fit = tr.fit_orientations(line, img)
    assert fit.status[0] == "degenerate" and np.all(np.isnan(fit.angles[0]))


def test_too_few_points_is_an_error():
    img = tr.project(np.array([[0.1, 0.3, 0.5]]), BODY)
    img[0, 2:] = np.nan  # only two labelled
    with pytest.raises(ValueError, match="at least 3"):
        tr.fit_orientations(BODY, img)
    # missing labels are allowed as long as 3 remain
    img = tr.project(np.array([[0.1, 0.3, 0.5]]), BODY)
    img[0, 3:] = np.nan
    fit = tr.fit_orientations(BODY, img)
    assert fit.n_points[0] == 3 and np.allclose(fit.angles, [[0.1, 0.3, 0.5]], atol=1e-6)


def test_pitch_amplitude_methods():
    pitch = np.radians([1.0, 4.0, -2.0, 0.5])
    se = np.radians([0.1, 0.3, 0.4, 0.1])
    ext = tr.pitch_amplitude_extremes(pitch, se)
    assert ext["i_max"] == 1 and ext["i_min"] == 2
    assert np.isclose(np.degrees(ext["amplitude"]), 3.0)
    assert np.isclose(np.degrees(ext["stderr"]), 0.25)  # 0.5 * hypot(0.3, 0.4)
    t = np.arange(120) / 60.0
    y = np.radians(0.7 + 2.5 * np.sin(2 * np.pi * 9.2 * t + 0.3))
    per = tr.periodic_pitch_fit(t, y, 9.0)
    assert np.isclose(np.degrees(per["amplitude"]), 2.5, atol=1e-3)
    assert np.isclose(per["frequency"], 9.2, atol=2e-3) and np.isclose(np.degrees(per["mean"]), 0.7, atol=1e-3)


def test_scale_from_points():
    out = tr.scale_from_points([[0, 0], [10, 10]], [[300, 400], [310, 410]], 0.30)  # 500 px in both frames
    assert np.isclose(out["scale"], 0.30 / 500) and np.isclose(out["stderr"], 0.0)
    out = tr.scale_from_points([[0, 0], [0, 0]], [[0, 498], [0, 502]], 0.30)
    assert np.isclose(out["scale"], 0.30 / 500)
    assert np.isclose(out["stderr"], 0.30 / 500 * (np.std([498, 502], ddof=1) / np.sqrt(2)) / 500)
    with pytest.raises(ValueError):
        tr.scale_from_points([[1, 1]], [[1, 1]], 0.3)


# ----------------------------------------------------------------------------- rotations against scipy


def test_rotations_match_scipy_zyx_convention():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(21)
    A = np.column_stack([rng.uniform(-np.pi, np.pi, 200), rng.uniform(-1.5, 1.5, 200), rng.uniform(-np.pi, np.pi, 200)])
    ref = Rotation.from_euler("ZYX", A[:, ::-1]).as_matrix()  # intrinsic Z-Y-X = Rz(ψ) Ry(θ) Rx(φ)
    assert np.allclose(rot.rotation_matrix(*A.T), ref, atol=1e-14)
    assert np.allclose(rot.body_rotation(*A.T), ref, atol=1e-14)
    for f, axis in ((rot.rot_x, "x"), (rot.rot_y, "y"), (rot.rot_z, "z")):
        assert np.allclose(f(A[:, 0]), Rotation.from_euler(axis, A[:, :1]).as_matrix(), atol=1e-14)
    euler = Rotation.from_matrix(ref).as_euler("ZYX")[:, ::-1]  # (roll, pitch, yaw), |pitch| <= pi/2
    assert np.allclose(rot.euler_from_matrix(ref), euler, atol=1e-10)
    assert np.allclose(np.stack(rot.euler_from_rotation(ref), -1), euler, atol=1e-10)
    # complex step through the elementary rotations (what scipy cannot do)
    h = 1e-20
    d = rot.rot_y(0.3 + 1j * h).imag / h
    assert np.allclose(d, [[-np.sin(0.3), 0, np.cos(0.3)], [0, 0, 0], [-np.cos(0.3), 0, -np.sin(0.3)]])


# ----------------------------------------------------------------------------- one Procrustes, both uses


def test_closed_form_rotation_is_exact_on_clean_data_with_and_without_centring():
    A = np.array([[0.2, -0.4, 1.3], [2.8, 1.1, -2.0]])
    R = tr.rotation_matrix(*A.T)
    img = tr.project(A, BODY)
    m = np.ones(img.shape[:2], bool)
    assert np.allclose(tr.closed_form_rotation(BODY, img, m), R, atol=1e-12)
    shifted = img + np.array([3e-3, -1e-3])  # an unknown image offset of the centroid
    centre = (shifted.mean(1), np.broadcast_to(BODY.mean(0), (2, 3)))
    assert np.allclose(tr.closed_form_rotation(BODY, shifted, m, centre=centre), R, atol=1e-12)
    assert not np.allclose(tr.closed_form_rotation(BODY, shifted, m), R, atol=1e-3)


# ----------------------------------------------------------------------------- spread starts only where needed


def _synthetic_sequence(centroid):
    from beerepro.synthetic import pose as sp

    geo = sp.robot_geometry().set_index("point")
    S = geo.loc[list(sp.LABELLED), ["x_m", "y_m", "z_m"]].to_numpy()
    t = np.arange(600) / sp.FRAME_RATE
    img = tr.project(sp.true_motion(t), S) + np.random.default_rng(8).normal(0, 1.5 * sp.SCALE_M_PER_PX,
                                                                               (len(t), len(S), 2))
    if centroid == "fitted":
        img -= np.random.default_rng(9).normal(0, 1.5 * sp.SCALE_M_PER_PX, (len(t), 1, 2))
    img[[7, 300], 2] = np.nan  # a few unlabelled points
    img[100] += np.random.default_rng(10).normal(0, 40 * sp.SCALE_M_PER_PX, img[100].shape)  # a bad frame
    return S, img


@pytest.mark.slow
@pytest.mark.parametrize("centroid", ["labelled", "fitted"])
def test_flagged_spread_starts_equal_the_full_multistart(centroid):
    S, img = _synthetic_sequence(centroid)
    full = tr.fit_orientations(S, img, centroid=centroid, spread="all")
    lazy = tr.fit_orientations(S, img, centroid=centroid)
    assert full.spread.all() and 0 < lazy.spread.sum() < 0.05 * len(img)
    assert lazy.spread[100]  # the mislabelled frame's χ² is improbable: it gets every start
    assert np.array_equal(lazy.status, full.status)
    # every frame: the same minimum (to the solver's tolerance); flagged frames: the same numbers exactly
    assert np.abs(tr.wrap_angle(lazy.angles - full.angles)).max() < 1e-7
    assert np.allclose(lazy.stderr, full.stderr, rtol=1e-6) and np.allclose(lazy.cost, full.cost, rtol=1e-9)
    assert lazy.noise == pytest.approx(full.noise, rel=1e-9)
    f = lazy.spread
    for name in ("angles", "stderr", "cost", "alt_angles", "delta_chi2"):
        assert np.array_equal(getattr(lazy, name)[f], getattr(full, name)[f], equal_nan=True), name
    # the unsquared loss always runs every start
    assert tr.fit_orientations(S, img[:20], centroid=centroid, loss="paper").spread.all()


def test_flagged_spread_starts_keep_ambiguity_of_coplanar_points():
    flat = np.array([[20, 0, 0], [-20, 0, 0], [0, 20, 0], [0, -14, 0.0]]) * 1e-3
    A = np.array([[0.1, 0.3, 0.5], [-0.25, -0.2, 1.0]])
    img = tr.project(A, flat) + np.random.default_rng(1).normal(0, 1e-5, (2, 4, 2))
    lazy, full = (tr.fit_orientations(flat, img, noise=1e-5, spread=s) for s in ("flagged", "all"))
    assert list(lazy.status) == ["ambiguous", "ambiguous"] and lazy.spread.all()
    assert np.array_equal(lazy.angles, full.angles) and np.array_equal(lazy.alt_angles, full.alt_angles)


def test_misfit_screen_matches_the_chi2_quantile():
    from scipy.stats import chi2

    from beerepro.physics.tracking.uncertainty import misfit

    dof = np.array([3, 5, 19, 21, 60])
    q = chi2.isf(1e-3, dof)
    assert not misfit(0.98 * q, dof, 1e-3).any() and misfit(1.02 * q, dof, 1e-3).all()


# ----------------------------------------------------------------------------- solve: the pose and scale experiments


def test_pose_solve_on_the_synthetic_sequence():
    from beerepro.synthetic import pose as sp

    df, ang = sp.make_labels(seed=3, n_frames=90)
    geo = sp.robot_geometry().set_index("point").loc[list(sp.LABELLED)]
    names = list(geo.index)
    frames = np.sort(df["frame"].unique())
    cen = df[df["point"] == "centroid"].set_index("frame").loc[frames, ["u_px", "v_px"]].to_numpy()
    px = np.stack([df[df["point"] == n].set_index("frame").loc[frames, ["u_px", "v_px"]].to_numpy() for n in names], 1)
    p = tr.PoseParams(scale=sp.SCALE_M_PER_PX, view="paper", loss="squares", centroid="fitted", pixel_noise=0.0,
                      frame_rate=sp.FRAME_RATE, flapping_frequency=sp.FLAP_HZ, spread_starts=8, ambiguity_chi2=9.0,
                      min_periodic_frames=12)
    sol = tr.solve(p, tr.PoseData(frames, cen, px, geo[["x_m", "y_m", "z_m"]].to_numpy(), tuple(names)))
    assert sol.counts == {"ok": 90, "ambiguous": 0, "degenerate": 0}
    assert np.allclose(sol.time, frames / sp.FRAME_RATE)
    assert sol.pitch_amplitude == sol.periodic["amplitude"]
    assert abs(np.degrees(sol.pitch_amplitude) - sp.PITCH_AMP_DEG) < 4 * np.degrees(sol.periodic["stderr"])
    # the extremes are the frames of largest and smallest pitch, and the model lands on the labels
    i, j = sol.extreme_frames
    assert sol.fit.angles[i, 1] == np.nanmax(sol.fit.angles[:, 1]) and sol.fit.angles[j, 1] == np.nanmin(
        sol.fit.angles[:, 1])
    assert np.sqrt(np.nanmean(np.sum((sol.model_px - px) ** 2, -1))) < 3 * sp.PIXEL_NOISE
    assert sol.noise_px == pytest.approx(sp.PIXEL_NOISE, rel=0.15)
    assert (sol.point_frames == 90).all() and np.all(sol.point_rms_px < 3 * sp.PIXEL_NOISE)


def test_scale_solve():
    p = tr.ScaleParams(known_length=0.30, point_a="a", point_b="b")
    out = tr.scale.solve(p, [0, 1], [[0, 0], [0, 0]], [[0, 498], [0, 502]])
    assert out.scale == pytest.approx(0.30 / 500) and out.pixels_per_mm == pytest.approx(500 / 300)
    assert np.allclose(out.frame_scale, [0.30 / 498, 0.30 / 502]) and list(out.frames) == [0, 1]
