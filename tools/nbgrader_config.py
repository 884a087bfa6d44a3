"""nbgrader configuration of an nblib course (copied into the course directory by ``tools/course.py``).

The course directory holds this file, ``source/<NN-name>/<NN-name>.ipynb``
(the teacher copies: solutions, hidden tests, mutation cases) and, once
nbgrader has run, ``release/``, ``submitted/``, ``autograded/``,
``feedback/`` and ``gradebook.db``.  Run every ``nbgrader`` command from
the course directory.

What differs from nbgrader's defaults, and why:

* ``ClearSolutions`` writes ``pass  # YOUR CODE HERE`` (not ``raise
  NotImplementedError()``), as ``make student`` does: a student's notebook
  runs to the end before every exercise is done, each check printing one
  line, *not yet (no answer yet)*.  The checks still fail under nbgrader
  (``nblib.selfcheck.check`` raises when ``NBGRADER_EXECUTION`` is set), so
  ``nbgrader validate`` and ``autograde`` count an unanswered exercise as
  failed.
* ``ExpandAnswerCells`` removes cell-level ``jupyter.source_hidden`` from
  answer cells of the release (a collapsed ``# YOUR CODE HERE`` cell is
  easy to miss).
* ``OverwriteCellsKeepHiddenTests`` replaces nbgrader's ``OverwriteCells``
  in ``autograde``.  nbgrader stores a check cell's checksum *with* its
  hidden tests but releases it *without* them, so every honest submission
  logs "Attribute 'checksum' for cell ... has changed!" for every check
  cell with hidden tests (jupyter/nbgrader#1961) and a tampered cell looks
  like all the others.  The replacement puts the hidden tests back silently
  when the submitted cell is exactly the released one; any other change to
  a locked cell is still reported and overwritten, so with this
  configuration a checksum warning in the autograde log means a student
  edited a locked cell.
"""

import copy
import os

from nbgrader import utils
from nbgrader.api import MissingEntry
from nbgrader.preprocessors import (
    CheckCellMetadata,
    ClearHiddenTests,
    ClearMarkScheme,
    ClearOutput,
    ClearSolutions,
    ComputeChecksums,
    DeduplicateIds,
    IncludeHeaderFooter,
    InstantiateTests,
    LockCells,
    NbGraderPreprocessor,
    OverwriteCells,
    OverwriteKernelspec,
    SaveCells,
)

CODE_STUB = "pass  # YOUR CODE HERE"
TEXT_STUB = "YOUR ANSWER HERE"


class ExpandAnswerCells(NbGraderPreprocessor):
    """Remove ``jupyter.source_hidden`` from answer (solution) cells."""

    def preprocess_cell(self, cell, resources, index):
        if utils.is_solution(cell):
            jupyter = cell.metadata.get("jupyter", {})
            jupyter.pop("source_hidden", None)
            if "jupyter" in cell.metadata and not jupyter:
                del cell.metadata["jupyter"]
        return cell, resources


class OverwriteCellsKeepHiddenTests(OverwriteCells):
    """``OverwriteCells`` without the false checksum warning for cells with hidden tests (nbgrader#1961)."""

    def preprocess_cell(self, cell, resources, cell_index):
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if grade_id is not None and utils.is_locked(cell):
            try:
                source_cell = self.gradebook.find_source_cell(
                    grade_id, self.notebook_id, self.assignment_id
                )
            except MissingEntry:
                source_cell = None
            if (
                source_cell is not None
                and source_cell.locked
                and cell.cell_type == source_cell.cell_type
            ):
                released = copy.deepcopy(cell)
                released.source = source_cell.source
                released, _ = ClearHiddenTests().preprocess_cell(
                    released, {}, cell_index
                )
                if (
                    released.source != source_cell.source
                    and released.source == cell.source
                ):
                    cell.source = (
                        source_cell.source
                    )  # the student changed nothing: put the hidden tests back
        return super().preprocess_cell(cell, resources, cell_index)


c = get_config()  # noqa: F821  (defined by traitlets when it loads this file)
c.CourseDirectory.root = os.path.dirname(os.path.abspath(__file__))
c.CourseDirectory.course_id = "nblib"
c.CourseDirectory.db_url = "sqlite:///" + os.path.join(
    c.CourseDirectory.root, "gradebook.db"
)

c.ClearSolutions.code_stub = {"python": CODE_STUB}
c.ClearSolutions.text_stub = TEXT_STUB
c.ClearSolutions.enforce_metadata = True
c.ClearHiddenTests.enforce_metadata = True

c.GenerateAssignment.preprocessors = [
    IncludeHeaderFooter,
    InstantiateTests,
    LockCells,
    ClearSolutions,
    ClearOutput,
    ExpandAnswerCells,
    CheckCellMetadata,
    ComputeChecksums,
    SaveCells,
    ClearHiddenTests,
    ClearMarkScheme,
    ComputeChecksums,
    CheckCellMetadata,
]
c.Autograde.sanitize_preprocessors = [
    ClearOutput,
    DeduplicateIds,
    OverwriteKernelspec,
    OverwriteCellsKeepHiddenTests,
    CheckCellMetadata,
]
c.Execute.timeout = (
    300  # seconds per cell; the longest chapter cell takes well under a minute
)
