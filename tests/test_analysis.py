import numpy as np
import pytest

from eom_course.analysis import (
    amplitude,
    crossing_times,
    dominant_frequency,
    period_from_crossings,
    spectrum,
)

T = np.linspace(0, 10, 1001)


def test_amplitude_of_sine_and_of_many_cases():
    x = np.vstack([0.25 * np.sin(2 * np.pi * 0.6 * T), 2 + np.cos(T)])
    np.testing.assert_allclose(amplitude(x), [0.25, 1.0], atol=1e-3)


def test_spectrum_peak_height_and_position():
    x = 0.3 * np.sin(2 * np.pi * 1.5 * T)
    f, a = spectrum(T, x)
    assert f[np.argmax(a)] == pytest.approx(1.5, abs=0.01)
    assert a.max() == pytest.approx(0.3, rel=0.02)


def test_dominant_frequency_ignores_the_mean():
    x = np.vstack([5 + np.sin(2 * np.pi * 0.61 * T), np.sin(2 * np.pi * 2.0 * T)])
    np.testing.assert_allclose(dominant_frequency(T, x), [0.61, 2.0], atol=0.01)


def test_crossings_and_period():
    x = np.sin(2 * np.pi * T / 1.7)
    up = crossing_times(T, x, direction=1)
    np.testing.assert_allclose(up[:3], [1.7, 3.4, 5.1], atol=1e-4)
    assert period_from_crossings(up) == pytest.approx(1.7, abs=1e-4)
    both = crossing_times(T, x, direction=0)
    assert len(both) == 2 * len(up) or len(both) == 2 * len(up) + 1
    assert np.isnan(period_from_crossings(up[:1]))


def test_record_must_be_evenly_sampled():
    t = np.r_[0.0, 0.1, 0.3, 0.4, 0.5]
    with pytest.raises(ValueError, match="equally spaced"):
        spectrum(t, np.ones(5))
