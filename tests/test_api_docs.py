"""The public API can be learnt from its docstrings: every function of ``urr2rru.__all__``
has numpydoc Parameters, Returns and Examples sections, and every example runs and shows
what it says (doctest)."""

import doctest
import inspect

import pytest

import urr2rru

FUNCTIONS = [name for name in urr2rru.__all__
             if inspect.isfunction(getattr(urr2rru, name))]


def test_the_api_lists_the_entries_a_user_starts_from():
    for name in ("inverse_kinematics", "input_angles", "forward_kinematics", "input_jacobian",
                 "actuated_joint_jacobian", "velocity_matrices", "local_transmission_index",
                 "workspace_search", "search_box", "evaluate_design", "INDICES"):
        assert name in urr2rru.__all__, name


@pytest.mark.parametrize("name", FUNCTIONS)
def test_numpydoc_sections(name):
    doc = inspect.getdoc(getattr(urr2rru, name)) or ""
    for section in ("Parameters", "Returns", "Examples"):
        assert f"\n{section}\n{'-' * len(section)}\n" in doc, (name, section)


@pytest.mark.parametrize("name", FUNCTIONS)
def test_examples_run(name):
    obj = getattr(urr2rru, name)
    tests = doctest.DocTestFinder(recurse=False).find(obj, name, globs=vars(
        inspect.getmodule(obj)).copy())
    assert tests, f"{name}: no docstring"
    assert tests[0].examples, f"{name}: no example"
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    for test in tests:
        runner.run(test)
    assert runner.failures == 0, f"{name}: {runner.failures} failing examples"
