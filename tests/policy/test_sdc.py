"""SDC mapping: hand-built depth + class maps land in the computed BEV cells."""

import math

import pytest

torch = pytest.importorskip("torch")

from policy.models.sdc import derived_fx, sdc_map  # noqa: E402

H = W = 256
C = 256
FX = 160.0
SKY = 1000.0


pytestmark = pytest.mark.usefixtures("one_thread")


def _scene():
    """Depth everywhere = sky (ignored), classes = -1, plus hand-placed pixels."""
    depth = torch.full((1, 1, H, W), SKY)
    cls = torch.full((1, H, W), -1, dtype=torch.long)
    return depth, cls


def _put(depth, cls, v, u, d, k, b=0):
    depth[b, 0, v, u] = d
    cls[b, v, u] = k


def _cell(u, d, fx=FX, c=C, cov=64.0):
    """Expected (row, col) with Python's round (half to even, like torch.round)."""
    x = d * (u - W / 2) / fx
    return round((c - 1) - d * (c - 1) / cov), round((x + cov / 2) * (c - 1) / cov)


def test_derived_focal_length():
    assert derived_fx(256) == pytest.approx(167.8199, abs=1e-3)
    assert derived_fx(128) == pytest.approx(83.9100, abs=1e-3)
    assert derived_fx(256) == pytest.approx(200 / math.tan(math.radians(50)))


def test_centre_pixel_at_10m_lands_at_row_215_col_128():
    depth, cls = _scene()
    _put(depth, cls, 100, 128, 10.0, 1)
    sdc = sdc_map(depth, cls, fx=FX)
    assert sdc.shape == (1, 23, C, C)
    assert _cell(128, 10.0) == (215, 128)  # 255 - 39.84 -> 215; 127.5 -> 128 (even)
    assert sdc.sum().item() == 1.0
    assert sdc[0, 1, 215, 128].item() == 1.0


def test_lateral_pixel_uses_focal_length():
    depth, cls = _scene()
    _put(depth, cls, 140, 200, 20.0, 10)  # X = 20 * 72 / 160 = 9.0 m to the right
    sdc = sdc_map(depth, cls, fx=FX)
    assert _cell(200, 20.0) == (175, 163)
    assert sdc[0, 10].nonzero().tolist() == [[175, 163]]
    # left of centre mirrors around column 127.5
    depth, cls = _scene()
    _put(depth, cls, 140, 56, 20.0, 10)  # X = -9.0 m
    sdc = sdc_map(depth, cls, fx=FX)
    assert sdc[0, 10].nonzero().tolist() == [[175, 92]]


def test_highest_point_wins_and_multi_hot_keeps_both():
    depth, cls = _scene()
    _put(depth, cls, 100, 128, 10.0, 1)  # building above the horizon (v < H/2)
    _put(depth, cls, 200, 128, 10.0, 7)  # road below, same depth and column
    high = sdc_map(depth, cls, fx=FX, mode="highest")
    multi = sdc_map(depth, cls, fx=FX, mode="multi_hot")
    assert high[0, :, 215, 128].nonzero().flatten().tolist() == [1]
    assert high.sum().item() == 1.0
    assert multi[0, :, 215, 128].nonzero().flatten().tolist() == [1, 7]
    assert multi.sum().item() == 2.0


def test_highest_picks_the_top_of_a_column_and_ties_go_to_lowest_id():
    depth, cls = _scene()
    for v, k in ((30, 5), (60, 1), (150, 8), (220, 7)):  # pole on top at v=30
        _put(depth, cls, v, 128, 10.0, k)
    _put(depth, cls, 30, 129, 10.0, 3)  # same height, same cell: col round(127.75)
    sdc = sdc_map(depth, cls, fx=FX)
    assert sdc[0, :, 215, 128].nonzero().flatten().tolist() == [3]
    multi = sdc_map(depth, cls, fx=FX, mode="multi_hot")
    assert multi[0, :, 215, 128].nonzero().flatten().tolist() == [1, 3, 5, 7, 8]


def test_out_of_range_sky_and_ignored_labels_are_dropped():
    depth, cls = _scene()
    _put(depth, cls, 200, 128, 70.0, 7)  # beyond 64 m
    _put(depth, cls, 200, 0, 30.0, 7)  # X = -24 m: inside
    _put(depth, cls, 200, 10, 50.0, 7)  # X = -36.9 m: outside
    _put(depth, cls, 200, 128, 5.0, -1)  # ignored label
    _put(depth, cls, 201, 128, 5.0, 23)  # label >= n_classes
    cls[0, 0, :] = 13  # sky row at 1000 m
    sdc = sdc_map(depth, cls, fx=FX)
    assert sdc.sum().item() == 1.0
    r, c = _cell(0, 30.0)
    assert (r, c) == (135, 32)
    assert sdc[0, 7, r, c].item() == 1.0


def test_batched_and_cpu_grid():
    depth = torch.full((2, 1, 128, 128), SKY)
    cls = torch.full((2, 128, 128), -1, dtype=torch.long)
    _put(depth, cls, 40, 64, 32.0, 9, b=0)
    _put(depth, cls, 40, 64, 16.0, 4, b=1)
    sdc = sdc_map(depth, cls, fx=80.0, cells=128)
    assert sdc.shape == (2, 23, 128, 128)
    # row = round(127 - d * 127 / 64): 32 m -> 63.5 -> 64 (even); 16 m -> 95.25 -> 95
    assert sdc[0, 9].nonzero().tolist() == [[64, 64]]
    assert sdc[1, 4].nonzero().tolist() == [[95, 64]]
    assert sdc.sum().item() == 2.0


def test_errors_are_specific():
    depth, cls = _scene()
    with pytest.raises(ValueError, match="expected sdc mode"):
        sdc_map(depth, cls, fx=FX, mode="count")
    with pytest.raises(ValueError, match="expected classes of shape"):
        sdc_map(depth, cls[:, :10], fx=FX)
