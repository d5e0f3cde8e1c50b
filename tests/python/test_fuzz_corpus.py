"""The fuzz targets' corpora through the Python loaders: every input that once crashed or
stretched the C++ loaders either loads or raises ConfigError (a ValueError), never
anything else. Under the sanitized build this runs with AddressSanitizer preloaded."""
import pathlib

import numpy as np
import pytest

import cheetah_mmc as mmc

CORPUS = pathlib.Path(__file__).resolve().parent.parent / "fuzz" / "corpus"


def inputs(target):
    return sorted(CORPUS.joinpath(target).iterdir())


@pytest.mark.parametrize("path", inputs("scenario"), ids=lambda p: p.name)
def test_a_scenario_input_loads_or_is_a_config_error(path):
    data = path.read_bytes()
    yaml, _, rest = data.partition(b"\0")
    overrides = [o.decode("utf-8", "replace") for o in rest.split(b"\0")] if rest else []
    try:
        scenario = mmc.parse_scenario(yaml.decode("utf-8", "replace"), overrides, source=path.name)
    except mmc.ConfigError as e:
        assert str(e), "a ConfigError must say what is wrong"
        return
    # what loads saves and reloads to the same scenario
    assert mmc.parse_scenario(scenario.to_yaml()).to_yaml() == scenario.to_yaml()


@pytest.mark.parametrize("path", inputs("map"), ids=lambda p: p.name)
def test_a_map_file_loads_or_is_a_config_error(path):
    try:
        m = mmc.MotorMap.load(str(path))
    except mmc.ConfigError as e:
        assert path.name in str(e)
        return
    assert np.all(np.isfinite(m.lookup(np.zeros(m.n_in))))
