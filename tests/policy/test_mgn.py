"""MGN (the paper code's x13/train.py) on a small 7-task, two-shared-layer toy model."""

import pytest

torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402
from torch.utils.data import DataLoader  # noqa: E402

from policy.train.mgn import MGN  # noqa: E402
from policy.train.trainer import train_epoch  # noqa: E402

TASKS = ("seg", "wp", "str", "thr", "brk", "redl", "stops")
ON_A = ("seg", "redl", "stops")  # like x13: RGB head conv; the rest on the fusion conv
SCALE = {"seg": 4.0, "wp": 3.0, "str": 0.5, "thr": 1.0, "brk": 0.2, "redl": 2.0,
         "stops": 0.1}  # fmt: skip


class Toy(nn.Module):
    """Two shared layers, one linear head per task, different gradient scales."""

    name = "toy"
    TASKS = TASKS
    INPUTS = ("x",)

    def __init__(self):
        super().__init__()
        self.trunk = nn.Linear(4, 8)
        self.shared_a = nn.Linear(8, 8)
        self.shared_b = nn.Linear(8, 8)
        self.heads = nn.ModuleDict({t: nn.Linear(8, 1) for t in TASKS})

    def forward(self, batch):
        h = torch.tanh(self.trunk(batch["x"]))
        a, b = torch.tanh(self.shared_a(h)), torch.tanh(self.shared_b(h))
        return {t: SCALE[t] * self.heads[t](a if t in ON_A else b)[:, 0] for t in TASKS}

    def losses(self, outputs, batch):
        return {t: (outputs[t] - batch[t]).abs().mean() for t in TASKS}

    def mgn_shared_params(self):
        return {
            t: (self.shared_a if t in ON_A else self.shared_b).weight for t in TASKS
        }


def _data(n=32, seed=0):
    g = torch.Generator().manual_seed(seed)
    x = torch.randn(n, 4, generator=g)
    items = []
    for i in range(n):
        item = {"x": x[i]}
        for k, t in enumerate(TASKS):
            item[t] = torch.sin(x[i, k % 4] * (k + 1)) * SCALE[t]
        items.append(item)
    return items


def _batch(items):
    return {k: torch.stack([it[k] for it in items]) for k in items[0]}


def _model(seed=0):
    torch.manual_seed(seed)
    return Toy()


def test_code_variant_one_update_is_w_minus_lr_loss_then_renormalised():
    model, data = _model(), _data()
    mgn = MGN(TASKS, model.mgn_shared_params(), lr=0.01, variant="code")
    b = _batch(data[:8])
    losses = model.losses(model(b), b)
    mgn.set_initial(losses)
    lgrad = mgn.update(losses, mgn.total(losses))
    lv = torch.stack([losses[t] for t in TASKS]).detach()
    assert torch.allclose(mgn.weights.detach(), 1.0 - 0.01 * lv, atol=1e-7)
    assert lgrad > 0.0
    mgn.end_epoch()
    want = (1.0 - 0.01 * lv) * 7.0 / (7.0 - 0.01 * lv.sum())
    assert torch.allclose(mgn.weights.detach(), want, atol=1e-6)
    assert float(mgn.weights.detach().sum()) == pytest.approx(7.0, abs=1e-5)


def test_paper_variant_one_update_matches_the_hand_gradient():
    model, data = _model(), _data()
    shared = model.mgn_shared_params()
    mgn = MGN(TASKS, shared, lr=0.01, alpha=1.5, variant="paper")
    b0, b1 = _batch(data[:8]), _batch(data[8:16])
    with torch.no_grad():
        l0 = model.losses(model(b0), b0)
    mgn.set_initial(l0)
    losses = model.losses(model(b1), b1)
    # by hand: n_i = ||dL_i/dW||, G_i = w_i n_i (w = 1), targets (G_avg r_i)^1.5
    n = torch.stack(
        [
            torch.autograd.grad(losses[t], shared[t], retain_graph=True)[0].norm()
            for t in TASKS
        ]  # fmt: skip
    )
    lv = torch.stack([losses[t] for t in TASKS]).detach()
    lhat = lv / torch.stack([l0[t] for t in TASKS])
    r = lhat / lhat.mean()
    c = (n.mean() * r) ** 1.5
    want_grad = torch.sign(n - c) * n
    lgrad = mgn.update(losses, mgn.total(losses))
    assert lgrad == pytest.approx(float((n - c).abs().sum()), rel=1e-5)
    assert torch.allclose(mgn.weights.detach(), 1.0 - 0.01 * want_grad, atol=1e-6)
    # the model still got exactly the gradient of the total loss (no 2nd-order term)
    g_model = model.trunk.weight.grad.clone()
    model.zero_grad()
    out = model(b1)
    sum(model.losses(out, b1).values()).backward()
    assert torch.allclose(g_model, model.trunk.weight.grad, atol=1e-6)


def _run(variant, lr, epochs=6):
    model, data = _model(), _data()
    mgn = MGN(TASKS, model.mgn_shared_params(), lr=lr, variant=variant)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-2)
    loader = DataLoader(data, batch_size=8, shuffle=True,
                        generator=torch.Generator().manual_seed(0))  # fmt: skip
    for _ in range(epochs):
        train_epoch(model, loader, opt, mgn, torch.device("cpu"))
    return mgn.weights.detach()


def test_paper_variant_moves_weights_and_renormalises_to_seven():
    w = _run("paper", lr=0.05)
    assert float(w.sum()) == pytest.approx(7.0, abs=1e-5)
    assert float((w - 1.0).abs().max()) > 0.05  # moved away from 1
    # heavier-gradient tasks lose weight: seg (scale 4) ends below stops (scale 0.1)
    assert float(w[TASKS.index("seg")]) < float(w[TASKS.index("stops")])


def test_code_variant_keeps_weights_near_one():
    w = _run("code", lr=1e-4)
    assert float(w.sum()) == pytest.approx(7.0, abs=1e-5)
    assert float((w - 1.0).abs().max()) < 2e-3  # measured 7.2e-4 (paper: 0.33)


def test_fixed_weights_without_shared_params():
    model, data = _model(), _data()
    mgn = MGN(TASKS, None)
    b = _batch(data[:8])
    losses = model.losses(model(b), b)
    assert mgn.update(losses, mgn.total(losses)) == 0.0
    mgn.end_epoch()
    assert mgn.as_list() == [1.0] * 7
    assert model.trunk.weight.grad is not None


def test_state_round_trip_and_errors():
    model = _model()
    mgn = MGN(TASKS, model.mgn_shared_params(), init_weights=[2, 1, 1, 1, 1, 0.5, 0.5])
    assert mgn.target_sum == 7.0
    other = MGN(TASKS, model.mgn_shared_params())
    other.load_state_dict(mgn.state_dict())
    assert other.as_list() == mgn.as_list()
    with pytest.raises(ValueError, match="expected variant"):
        MGN(TASKS, model.mgn_shared_params(), variant="gradnorm")
    with pytest.raises(ValueError, match="missing"):
        MGN(TASKS, {"seg": model.shared_a.weight})
