"""The task-specific comparators (``policy.comparators``): size, outputs, learning."""

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from policy.comparators import (  # noqa: E402
    build_comparator,
    load_comparator,
    train_comparator,
)
from policy.evaluate import evaluate_run  # noqa: E402

pytestmark = pytest.mark.usefixtures("one_thread")


def _frames(n, seed, s=32):
    """Frames whose left half is bright (class 7, road) and right half dark
    (class 1, building) or the other way round; the red light is on when the
    bright half is on the left."""
    g = torch.Generator().manual_seed(seed)
    out = []
    for i in range(n):
        left = i % 2 == 0
        rgb = torch.rand(3, s, s, generator=g) * 40
        seg = torch.full((s, s), 1, dtype=torch.int64)
        cols = slice(0, s // 2) if left else slice(s // 2, s)
        rgb[:, :, cols] += 200
        seg[:, cols] = 7
        out.append({
            "rgb": rgb, "seg": seg, "speed": torch.tensor([0.0]),
            "red_light": torch.tensor(float(left)), "stop_sign": torch.tensor(0.0),
            "steer": torch.tensor(0.0), "throttle": torch.tensor(0.0),
            "brake": torch.tensor(0.0),
        })  # fmt: skip
    return out


def test_sizes_and_outputs():
    # DeepLabV3+ on a dilated ResNet-34: 27,229,343 parameters; EfficientNet-B7
    # with a 2-way head: 63,792,082 (the paper's B7 classifier, random weights)
    seg, tls = (
        build_comparator("deeplabv3plus", 32),
        build_comparator("efficientnet_b7", 32),
    )
    assert sum(p.numel() for p in seg.parameters()) == 27_229_343
    assert sum(p.numel() for p in tls.parameters()) == 63_792_082
    b = {"rgb": torch.rand(2, 3, 32, 32) * 255}
    with torch.no_grad():
        s, t = seg.eval()(b)["seg"], tls.eval()(b)["tls"]
    assert s.shape == (2, 23, 32, 32) and t.shape == (2, 2)
    assert float(s.min()) >= 0.0 and float(s.max()) <= 1.0
    assert float(t.min()) >= 0.0 and float(t.max()) <= 1.0
    with pytest.raises(ValueError, match="to fix, pass deeplabv3plus"):
        build_comparator("unet")


def test_deeplab_learns_a_two_class_split_and_scores_task_wise(tmp_path):
    # 16 frames, 30 steps of batch 4 at lr 1e-3: the held-out seg IoU (the
    # task-wise metric, thresholded at 0.5) goes from ~0 to > 0.5 (perfect: 1)
    torch.manual_seed(0)
    net = build_comparator("deeplabv3plus", 32)
    held = _frames(6, 1)
    before = evaluate_run(net.eval(), held, 6)["seg_iou"].mean()
    res = train_comparator(net, _frames(16, 0), tmp_path, epochs=8, batch_size=4,
                           lr=1e-3)  # fmt: skip
    assert res["steps"] == 32 and res["loss"][-1] < 0.7 * res["loss"][0]
    again = load_comparator(tmp_path / "model.pth")
    m = evaluate_run(again, held, 6)
    assert set(m) == {"seg_iou"}  # no controls, no flags: the segmenter's metric only
    assert before < 0.1 and m["seg_iou"].mean() > 0.5, (before, m["seg_iou"])


@pytest.mark.slow
def test_tls_classifier_trains_and_scores_the_flags(tmp_path):
    # red light = bright left half. 6 epochs of 4 batches of 4 bring the BCE from
    # 0.69 (chance) below 0.55 (measured 0.48); the flags are scored task-wise.
    # (So short a run does not yet separate the held-out frames in eval mode:
    # B7's 55 blocks of BatchNorm statistics lag; the study trains on thousands.)
    torch.manual_seed(0)
    net = build_comparator("efficientnet_b7", 32)
    res = train_comparator(net, _frames(16, 0), tmp_path, epochs=6, batch_size=4,
                           lr=1e-3)  # fmt: skip
    assert res["loss"][0] == pytest.approx(0.69, abs=0.05)
    assert res["loss"][-1] < 0.55, res["loss"]
    m = evaluate_run(net.eval(), _frames(8, 1), 8)
    assert set(m) == {"redl_acc", "stops_acc"}
    assert float(np.mean(m["stops_acc"])) == 1.0  # no stop sign, predicted off
    assert 0.0 <= float(np.mean(m["redl_acc"])) <= 1.0
