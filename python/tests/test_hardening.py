"""Bad numbers and sizes given to neurohex.Reservoir, nrmse and Env are reported as the
documented exceptions (never a silent NaN, an unbounded allocation or a killed interpreter)."""

import math
import pickle

import numpy as np
import pytest

import neurohex


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_reservoir_refuses_non_finite_inputs_and_targets(bad):
    r, twin = neurohex.Reservoir(seed=1), neurohex.Reservoir(seed=1)
    r.learning = twin.learning = True
    assert r.step(0.1) == twin.step(0.1)
    with pytest.raises(neurohex.NumericalError, match="must be finite"):
        r.step(bad)
    with pytest.raises(neurohex.NumericalError, match="must be finite"):
        r.train(0.1, bad)
    with pytest.raises(neurohex.NumericalError, match="must be finite"):
        r.run(np.array([0.1, bad]))
    with pytest.raises(neurohex.NumericalError, match="must be finite"):
        r.fit(np.array([0.1, 0.2]), np.array([0.5, bad]))
    # the network is unchanged and still usable: it steps on as a twin that saw no bad value
    assert r.step(0.2) == twin.step(0.2)
    assert math.isfinite(r.step(0.3))
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(r)).state, r.state)  # still whole


def test_nrmse_refuses_non_finite_data_and_a_constant_target():
    with pytest.raises(ValueError, match="must be finite"):
        neurohex.nrmse([0.1, math.nan], [0.1, 0.2])
    with pytest.raises(ValueError, match="must be finite"):
        neurohex.nrmse([0.1, 0.2], [math.inf, 0.2])
    with pytest.raises(neurohex.NumericalError, match="zero variance"):
        neurohex.nrmse([0.1, 0.2], [0.5, 0.5])
    assert math.isfinite(neurohex.nrmse([0.1, 0.2], [0.1, 0.3]))


@pytest.mark.parametrize("kwargs", [dict(outputs=10**6), dict(inputs=10**9), dict(outputs=0),
                                    dict(size=5000, outputs=20)])
def test_reservoir_sizes_are_bounded(kwargs):
    with pytest.raises(ValueError):
        neurohex.Reservoir(**kwargs)


def test_env_refuses_a_height_field_too_fine_to_build():
    with pytest.raises(ValueError, match="uneven_cell_m"):
        neurohex.Env(scenario="uneven", uneven_cell_m=1e-9)
    with pytest.raises(ValueError, match="uneven_cell_m"):
        neurohex.Env(scenario="uneven", uneven_cell_m=1e-5)
