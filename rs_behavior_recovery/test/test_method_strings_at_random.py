"""Any text given as a method is a method or one clear error, never another exception."""

import numpy as np

from rs_behavior_recovery.methods import parse_method, robot_method

PIECES = [
    "ground_truth",
    "symbolic",
    "non_symbolic",
    "oracle",
    "/",
    ",",
    "=",
    "+sp",
    "naive",
    "naive25",
    "egreedy",
    "ie",
    "dynamic",
    "bayes",
    "calibrated",
    "views",
    "discovery",
    "k50",
    "epsilon",
    "0.1",
    "-1",
    "nan",
    "1e309",
    "dataset",
    "facing",
    ":",
    "os:path",
    "no_such:X",
    "",
    " ",
    "\x00",
    "é",
    "quantile",
    "z",
    "learner",
    "[1]",
    "{}",
    "..",
    "rs_util.config:merge",
]


def random_method(rng):
    return "".join(str(rng.choice(PIECES)) for _ in range(int(rng.integers(0, 8))))


def test_random_method_strings_are_read_or_refused_with_one_line_naming_the_text():
    rng = np.random.default_rng(3)
    read = refused = 0
    for _ in range(3000):
        text = random_method(rng)
        for parse in (parse_method, robot_method):
            try:
                choice = parse(text)
            except ValueError as error:  # rs_util.config.ConfigError is one too
                assert str(error) and "\n" not in str(error).strip(), text
                refused += 1
            else:
                assert isinstance(choice.config, dict)
                read += 1
    assert read > 50 and refused > 50
