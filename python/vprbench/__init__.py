"""vprbench: Visual Place Recognition evaluation, the C++ engine of the `vprbench` CLI from Python.

Everything the CLI computes, with the same numbers: metrics of score matrices and descriptors, datasets and
ground truth of every supported format, the built-in techniques, and whole runs with techniques written in
Python (results.json, report, resume). See docs/python.md.
"""
from ._vprbench import (  # noqa: F401
    Dataset,
    Descriptor,
    Error,
    GroundTruth,
    Technique,
    __version__,
    evaluate,
    evaluate_descriptors,
    load_dataset,
    load_ground_truth,
    run,
    techniques,
)

__all__ = [
    "Dataset",
    "Descriptor",
    "Error",
    "GroundTruth",
    "Technique",
    "evaluate",
    "evaluate_descriptors",
    "load_dataset",
    "load_ground_truth",
    "run",
    "techniques",
]
