"""Every example in the package's docstrings runs and prints what it shows."""

import doctest

import humanvib
import humanvib._humanvib as ext


def examples():
    """The docstrings of the package, its functions, classes, methods and properties."""
    objects = [humanvib, *[getattr(ext, n) for n in humanvib.__all__]]
    classes = [humanvib.Model, humanvib.Modes, humanvib.StateSpace, humanvib.TimeResponse,
               humanvib.Simulation, humanvib.Evaluation, humanvib.Sensitivity, humanvib.FitResult]
    for cls in classes:
        objects += [v for k, v in vars(cls).items() if not k.startswith("_")]
    return objects


def test_docstring_examples_run():
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(verbose=False)
    ran = 0
    for obj in examples():
        text = getattr(obj, "__doc__", None) or ""
        name = getattr(obj, "__qualname__", getattr(obj, "__name__", repr(obj)))
        test = parser.get_doctest(text, {"humanvib": humanvib}, name, None, 0)
        ran += len(test.examples)
        runner.run(test)
    assert runner.failures == 0, f"{runner.failures} docstring examples failed"
    # Every public function and class shows one.
    assert ran >= 20, ran
