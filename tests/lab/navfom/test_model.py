"""NavFoM model: token organisation, planning outputs, batching, losses, gradients, QA, config presets."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
import torch

from lab.navfom.config import NavFoMConfig
from lab.navfom.loss import IGNORE, NavSample, collate, nav_mse, next_token_targets, qa_ce
from lab.navfom.model import FrameTokens, NavFoM
from lab.types import ALPHA_TASK, VALID_DIMS, Family

INSTR = "walk past the red sofa and stop at the door"


@pytest.fixture(scope="module")
def model() -> NavFoM:
    return NavFoM.from_preset("tiny", seed=0).eval()


def frames(model: NavFoM, n_cams: int, n_hist: int, seed: int = 0) -> tuple[list[FrameTokens], list[FrameTokens]]:
    g = torch.Generator().manual_seed(seed)
    C = model.hidden_size
    phis = [2 * math.pi * i / n_cams for i in range(n_cams)]
    hist = [FrameTokens(float(t), p, torch.randn(4, C, generator=g)) for t in range(n_hist) for p in phis]
    cur = [FrameTokens(float(n_hist), p, torch.randn(64, C, generator=g)) for p in phis]
    return hist, cur


@pytest.mark.parametrize("n_cams", range(1, 9))
def test_sequence_length_and_layout(model: NavFoM, n_cams: int) -> None:
    hist, cur = frames(model, n_cams, n_hist=3)
    with torch.no_grad():
        seq = model.build_nav_sequence(INSTR, hist, cur)
        n_instr = len(model.text_ids(INSTR))
        assert seq.shape == (n_instr + len(hist) * (1 + 4) + n_cams * (1 + 64) + 1, model.hidden_size)
        torch.testing.assert_close(seq[:n_instr], model.embed_ids(model.text_ids(INSTR)))
        # first history frame-camera: its TVI then its 4 coarse tokens
        tvi0 = model.tvi.tokens("nav", [hist[0].t], [hist[0].phi])[0]
        torch.testing.assert_close(seq[n_instr], tvi0)
        torch.testing.assert_close(seq[n_instr + 1 : n_instr + 5], hist[0].tokens)
        # last camera of the current frame: TVI + 64 fine tokens right before the action token
        start = seq.shape[0] - 1 - 65
        torch.testing.assert_close(seq[start], model.tvi.tokens("nav", [cur[-1].t], [cur[-1].phi])[0])
        torch.testing.assert_close(seq[start + 1 : -1], cur[-1].tokens)
        assert torch.equal(seq[-1], model.action_token)


def test_history_is_put_in_time_order(model: NavFoM) -> None:
    hist, cur = frames(model, 2, n_hist=4)
    # frame-cameras arrive out of time order; within a time step the cameras keep their rig order (stable sort)
    shuffled = [hist[2 * step + cam] for step in (2, 0, 3, 1) for cam in (0, 1)]
    with torch.no_grad():
        assert torch.equal(model.build_nav_sequence(INSTR, shuffled, cur), model.build_nav_sequence(INSTR, hist, cur))


def test_wrong_token_counts_are_rejected(model: NavFoM) -> None:
    hist, cur = frames(model, 1, n_hist=1)
    with pytest.raises(ValueError, match=r"\(4, 128\)"):
        model.build_nav_sequence(INSTR, cur, cur)  # fine tokens where history needs coarse
    with pytest.raises(ValueError, match="at least one camera"):
        model.build_nav_sequence(INSTR, hist, [])


def test_plan_in_range_and_predict_scaled(model: NavFoM) -> None:
    hist, cur = frames(model, 4, n_hist=5)
    with torch.no_grad():
        seq = model.build_nav_sequence(INSTR, hist, cur)[None]
        norm = model.plan(seq, torch.ones(seq.shape[:2], dtype=torch.long))
    assert norm.shape == (1, 8, 4)
    assert float(norm.abs().max()) <= 1.0
    for fam in Family:
        out = model.predict(INSTR, hist, cur, fam)
        assert out.shape == (8, 4) and out.dtype == np.float64
        valid = np.asarray(VALID_DIMS[fam])
        np.testing.assert_allclose(out[:, valid], (norm[0].double().numpy() * np.asarray(ALPHA_TASK[fam]))[:, valid])
        assert np.all(out[:, ~valid] == 0.0)
        assert np.all(np.abs(out) <= np.asarray(ALPHA_TASK[fam]) + 1e-12)
    np.testing.assert_array_equal(model.predict(INSTR, hist, cur, "car"), model.predict(INSTR, hist, cur, Family.CAR))


def test_left_and_right_padding_match_single(model: NavFoM) -> None:
    seqs = []
    with torch.no_grad():
        for n_hist, seed in ((0, 1), (6, 2), (2, 3)):
            hist, cur = frames(model, 2, n_hist, seed)
            seqs.append(model.build_nav_sequence(INSTR, hist, cur))
        single = torch.cat([model.plan(s[None], torch.ones(1, s.shape[0], dtype=torch.long)) for s in seqs])
        Lmax, C = max(s.shape[0] for s in seqs), model.hidden_size
        for side in ("left", "right"):
            emb, mask = torch.zeros(3, Lmax, C), torch.zeros(3, Lmax, dtype=torch.long)
            for i, s in enumerate(seqs):
                sl = slice(Lmax - s.shape[0], Lmax) if side == "left" else slice(0, s.shape[0])
                emb[i, sl], mask[i, sl] = s, 1
            torch.testing.assert_close(model.plan(emb, mask), single, atol=1e-5, rtol=1e-4)


def test_nav_mse_masks_invalid_dims() -> None:
    g = torch.Generator().manual_seed(0)
    pred, target = torch.rand(2, 8, 4, generator=g), torch.rand(2, 8, 4, generator=g)
    valid = torch.tensor([VALID_DIMS[Family.INDOOR], VALID_DIMS[Family.UAV]])
    ref = nav_mse(pred, target, valid)
    changed = target.clone()
    changed[0, :, 2] += 100.0  # z of the ground robot: not a valid dim
    assert torch.equal(nav_mse(pred, changed, valid), ref)
    changed[1, :, 2] += 1.0  # z of the UAV is valid
    assert nav_mse(pred, changed, valid) > ref
    sq = (pred - target).square()
    manual = (sq[0][:, [0, 1, 3]].sum() + sq[1].sum()) / (8 * 3 + 8 * 4)
    torch.testing.assert_close(ref, manual)
    assert float(nav_mse(pred, target, torch.zeros(2, 4, dtype=torch.bool))) == 0.0


def test_nav_weights_scale_each_dims_squared_error_and_reach_the_batch() -> None:
    g = torch.Generator().manual_seed(0)
    pred, target = torch.rand(2, 8, 4, generator=g), torch.rand(2, 8, 4, generator=g)
    valid = torch.tensor([VALID_DIMS[Family.CAR], VALID_DIMS[Family.CAR]])
    weight = torch.tensor([[1.0, 10.0, 1.0, 10.0], [1.0, 1.0, 1.0, 1.0]])
    sq = (pred - target).square()
    manual = (sq[0][:, 0].sum() + 10 * sq[0][:, 1].sum() + 10 * sq[0][:, 3].sum() + sq[1][:, [0, 1, 3]].sum()) / 48
    torch.testing.assert_close(nav_mse(pred, target, valid, weight), manual)
    torch.testing.assert_close(nav_mse(pred, target, valid, torch.ones(2, 4)), nav_mse(pred, target, valid))
    # the model's nav_weights set the sample's weight for its family only; collate carries it, ones elsewhere
    weighted = NavFoM.from_preset("tiny", seed=1, nav_weights={"car": (1.0, 10.0, 1.0, 10.0)})
    emb = torch.zeros(3, weighted.llm.config.hidden_size)
    car = weighted.nav_sample(emb, np.zeros((8, 4)), "car")
    ground = weighted.nav_sample(emb, np.zeros((8, 4)), "indoor")
    assert car.weight.tolist() == [1.0, 10.0, 1.0, 10.0] and ground.weight is None
    assert collate([car, ground]).weight.tolist() == [[1.0, 10.0, 1.0, 10.0], [1.0, 1.0, 1.0, 1.0]]


def test_nav_weights_must_name_a_family_and_be_non_negative() -> None:
    from lab.navfom.config import NavFoMConfig

    with pytest.raises(ValueError, match=r"nav_weights\.boat"):
        NavFoMConfig.preset("tiny", nav_weights={"boat": (1.0, 1.0, 1.0, 1.0)})
    with pytest.raises(ValueError, match=r"nav_weights\.car"):
        NavFoMConfig.preset("tiny", nav_weights={"car": (1.0, -1.0, 1.0, 1.0)})


def test_qa_ce_matches_selected_positions() -> None:
    g = torch.Generator().manual_seed(0)
    logits = torch.randn(2, 6, 11, generator=g)
    labels = torch.tensor([[IGNORE, IGNORE, 3, 4, IGNORE, IGNORE], [IGNORE, IGNORE, IGNORE, 7, 1, 2]])
    sel, targets = next_token_targets(labels)
    assert targets.tolist() == [3, 4, 7, 1, 2]
    direct = torch.nn.functional.cross_entropy(logits[:, :-1][sel], targets)
    torch.testing.assert_close(qa_ce(logits, labels), direct)


def test_mixed_batch_loss_and_gradients() -> None:
    model = NavFoM.from_preset("tiny", seed=1).train()
    imgs = np.random.default_rng(0).integers(0, 256, (3, 64, 80, 3), dtype=np.uint8)
    fine, coarse = model.encode_images(imgs)  # with grad: the projector is trained
    hist = [FrameTokens(0.0, 0.0, coarse[0]), FrameTokens(1.0, 0.0, coarse[1])]
    nav = model.nav_sample(
        model.build_nav_sequence(INSTR, hist, [FrameTokens(2.0, 0.0, fine[2])]), np.full((8, 4), 0.3), "uav"
    )
    image_qa = model.qa_sample("what color is the chair ?", [FrameTokens(0.0, 0.0, fine[0])], "image", "red")
    video_qa = model.qa_sample("is there a door ?", [FrameTokens(t, 0.0, coarse[t]) for t in range(3)], "video", "yes")
    out = model.loss(collate([nav, image_qa, video_qa]))
    torch.testing.assert_close(out["loss"], 10.0 * out["nav_loss"] + out["qa_loss"])
    assert float(out["nav_loss"].detach()) > 0 and float(out["qa_loss"].detach()) > math.log(
        50
    )  # random init: near log(vocab)
    out["loss"].backward()
    for name, mod in {
        "projector": model.vision.projector,
        "E_base": model.tvi.e_base,
        "P_time": model.tvi.p_time,
        "P_angle": model.tvi.p_angle,
        "head": model.head,
        "E_A": model.action_token,
        "llm": model.llm.model.layers[0],
        "word embeddings": model.llm.get_input_embeddings(),
    }.items():
        params = [mod] if isinstance(mod, torch.nn.Parameter) else list(mod.parameters())
        norm = sum(float(p.grad.norm()) for p in params if p.grad is not None)
        assert norm > 0, f"no gradient reached {name}"
    assert all(p.grad is None for p in model.vision.dino.parameters())


def test_nav_only_and_qa_only_batches() -> None:
    model = NavFoM.from_preset("tiny", seed=2)
    hist, cur = frames(model, 1, n_hist=1)
    with torch.no_grad():
        nav = model.nav_sample(model.build_nav_sequence(INSTR, hist, cur), np.zeros((8, 4)), "indoor")
        assert isinstance(nav, NavSample) and nav.valid.tolist() == [True, True, False, True]
        out = model.loss(collate([nav]))
        assert float(out["qa_loss"]) == 0.0 and torch.equal(out["loss"], 10.0 * out["nav_loss"])
        qa = model.qa_sample("what is this ?", [FrameTokens(0.0, 0.0, cur[0].tokens)], "image", "a chair")
        out = model.loss(collate([qa]))
        assert float(out["nav_loss"]) == 0.0 and torch.equal(out["loss"], out["qa_loss"])


def test_generate_answer_greedy_matches_uncached(model: NavFoM) -> None:
    _, cur = frames(model, 1, n_hist=0)
    answer = model.generate_answer("what color is the bed ?", cur, "image", max_new_tokens=4)
    assert isinstance(answer, str)
    assert len(model.tokenizer(answer, add_special_tokens=False)["input_ids"]) <= 4
    # the KV-cached loop equals recomputing the whole sequence each step (no eos forced: compare raw argmax)
    with torch.no_grad():
        seq = model.qa_sequence("what color is the bed ?", cur, "image")[None]
        ids = []
        for _ in range(4):
            nxt = int(model.llm(inputs_embeds=seq).logits[0, -1].argmax())
            if nxt == model.tokenizer.eos_token_id:
                break
            ids.append(nxt)
            seq = torch.cat([seq, model.embed_ids([nxt])[None]], dim=1)
    assert answer == model.tokenizer.decode(ids, skip_special_tokens=True)
    video = model.generate_answer("how many doors ?", frames(model, 1, n_hist=3)[0], "video", max_new_tokens=2)
    assert len(model.tokenizer(video, add_special_tokens=False)["input_ids"]) <= 2


def test_from_preset_is_deterministic() -> None:
    a, b, c = (NavFoM.from_preset("tiny", seed=s).state_dict() for s in (0, 0, 1))
    assert a.keys() == b.keys()
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert not torch.equal(a["head.0.weight"], c["head.0.weight"])


def test_presets_validate() -> None:
    paper = NavFoMConfig.preset("paper")
    assert paper.llm["hidden_size"] == 3584 and paper.llm["num_hidden_layers"] == 28
    assert paper.llm["num_attention_heads"] == 28 and paper.llm["num_key_value_heads"] == 4
    assert paper.llm["vocab_size"] == 152064
    assert paper.patch_grid**2 == 576 and paper.fine_tokens == 64 and paper.coarse_tokens == 4
    assert paper.beta == 10.0 and paper.budget == 2048 and paper.eps == 0.1
    assert paper.alpha_task["uav"] == (7.93, 3.19, 7.85, 1.04)
    with_paths = NavFoMConfig.preset("paper", llm_path="/models/qwen2-7b", dinov2_path="/d", siglip_path="/s")
    assert with_paths.llm_path == "/models/qwen2-7b"
    tiny = NavFoMConfig.preset("tiny")
    assert tiny.llm["vocab_size"] == len(NavFoM.from_preset("tiny").tokenizer)
    deeper = NavFoMConfig.preset("tiny", llm={"num_hidden_layers": 4})  # a dict override merges key by key
    assert deeper.llm == {**tiny.llm, "num_hidden_layers": 4}
    with pytest.raises(ValueError, match="extra"):
        NavFoMConfig.preset("tiny", bogus=1)
    with pytest.raises(ValueError, match="grids"):
        NavFoMConfig.preset("tiny", fine_grid=32)
    with pytest.raises(ValueError, match="llm_path"):
        NavFoMConfig.preset("tiny", llm=None)
    with pytest.raises(ValueError, match="unknown"):
        NavFoMConfig.preset("huge")  # type: ignore[arg-type]


def test_import_lab_does_not_import_torch() -> None:
    code = "import sys, lab, lab.navfom, lab.navfom.config; assert 'torch' not in sys.modules, 'torch imported'"
    subprocess.run([sys.executable, "-c", code], check=True)
