# Typed stubs of thirdeye.markers.
import os
from typing import List, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

def write_sheet(path: PathLike, ids: Union[str, int, Sequence[int]] = "0", *,
                family: str = "DICT_6X6_250", marker_side: float = 50.0,
                paper: str = "A4", landscape: bool = False, quiet_zone: str = "2bits",
                labels: bool = True, dpi: float = 300.0) -> List[str]: ...
def write_board(path: PathLike, kind: str = "grid", *, dictionary: str = "DICT_6X6_250",
                size: Tuple[int, int] = (5, 7), marker_side: float = 40.0,
                separation: float = 10.0, square_side: float = 30.0, first_id: int = 0,
                paper: str = "A4", dpi: float = 300.0) -> List[str]: ...
