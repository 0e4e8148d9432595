"""Printable marker sheets and boards (what `thirdeye markers` writes)."""

import os
from typing import List, Sequence, Tuple, Union

from . import _core

PathLike = Union[str, "os.PathLike[str]"]


def _ids(ids: Union[str, int, Sequence[int]]) -> str:
    if isinstance(ids, str):
        return ids
    if isinstance(ids, int):
        return str(ids)
    return ",".join(str(int(i)) for i in ids)


def write_sheet(path: PathLike, ids: Union[str, int, Sequence[int]] = "0", *,
                family: str = "DICT_6X6_250", marker_side: float = 50.0,
                paper: str = "A4", landscape: bool = False, quiet_zone: str = "2bits",
                labels: bool = True, dpi: float = 300.0) -> List[str]:
    """Writes printable markers to `path` (.pdf, .svg or .png; several pages
    become name-1.svg, ...) and returns the files written.

    ids: "0-9,12", an int or a list of ints; family: an ArUco dictionary
    (DICT_6X6_250, ...) or an AprilTag family (tag36h11, ...); marker_side in
    mm; paper: A3, A4, A5, Letter, Legal or "<w>x<h>" mm; quiet_zone:
    "2bits" or "5mm"; dpi for PNG. thirdeye.Error (and no file) when the
    markers do not fit or a name is unknown.
    """
    return _core._write_marker_sheet(os.fspath(path), _ids(ids), family, float(marker_side),
                                     paper, bool(landscape), quiet_zone, bool(labels), float(dpi))


def write_board(path: PathLike, kind: str = "grid", *, dictionary: str = "DICT_6X6_250",
                size: Tuple[int, int] = (5, 7), marker_side: float = 40.0,
                separation: float = 10.0, square_side: float = 30.0, first_id: int = 0,
                paper: str = "A4", dpi: float = 300.0) -> List[str]:
    """Writes a board sheet (kind: grid, charuco or chessboard; size =
    markers or squares along x, y; sides in mm) and, for grid and ChArUco,
    the board definition (.plf) beside it for tracker.board; returns the
    files written."""
    return _core._write_board_sheet(os.fspath(path), kind, dictionary,
                                    (int(size[0]), int(size[1])), float(marker_side),
                                    float(separation), float(square_side), int(first_id), paper,
                                    float(dpi))


__all__ = ["write_sheet", "write_board"]
