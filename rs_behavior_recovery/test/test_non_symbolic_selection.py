"""Experience selection: appendix A's sliding-window cut-offs, both criteria, fixed k."""

import numpy as np
import pytest

from rs_behavior_recovery.non_symbolic.selection import (
    Criteria,
    ExperienceSelector,
    SelectionMode,
    SortedExperience,
    selected_arms,
)


def appendix_a(values, totals, m=10, threshold=1.0):
    """Appendix A written out step by step: ``values`` is a list of per-experience dicts
    {feature: value} in order of dissimilarity, ``totals`` the whole training set's."""

    def means(items):
        keys = sorted({key for item in totals for key in item})
        sums = {key: 0.0 for key in keys}
        counts = {key: 0 for key in keys}
        for item in items:
            for key, value in item.items():
                sums[key] += value
                counts[key] += 1
        return np.array([sums[key] / counts[key] if counts[key] else 0.0 for key in keys])

    if len(values) <= m:
        return len(values)  # no window to move: all experience
    w_i = means(values[:m])  # steps 1-2
    w_t = means(totals)  # step 3
    d_it = np.linalg.norm(w_i - w_t)  # step 4
    i = 0  # step 5
    while i + m < len(values):  # step 6: at most till the end
        window = values[i + 1 : i + 1 + m]  # (a) move the window one position
        w_c = means(window)  # (b)
        d_ic = np.linalg.norm(w_i - w_c)  # (c)
        with np.errstate(divide="ignore", invalid="ignore"):
            d_n = np.float64(d_ic) / d_it  # (d)
        i += 1  # (e)
        if d_n > threshold:
            break
    return m + i  # step 7


def sorted_experience(distance, action, reward, n_actions=4):
    return SortedExperience.complete(
        np.asarray(distance, float)[None],
        np.asarray(action)[None],
        np.asarray(reward, float)[None],
        n_actions,
    )


def cut(experience, **kwargs):
    result = ExperienceSelector(**kwargs).cutoffs(experience)
    return int(result.k[0]), int(result.dissimilarity[0]), int(result.score[0])


# -- hand-made sequences with a known cut-off ------------------------------------------------
def test_the_score_criterion_cuts_once_the_window_is_as_far_from_the_start_as_the_whole_set():
    # 12 successes of action 0 (state A), then 8 failures of action 0 (state B). The window
    # mean falls 1.0, ..., 0.6 (= the total mean: d_n = 1, not > 1), 0.5: i = 7, k = 17.
    e = sorted_experience(np.arange(20), [0] * 20, [1.0] * 12 + [0.0] * 8)
    assert cut(e, criteria=Criteria.SCORE)[0] == 17


def test_the_dissimilarity_criterion_cuts_after_a_jump_in_dissimilarity():
    # 12 experiences at 1.0, then 8 at 3.0: the same walk as above on the mean distance.
    e = sorted_experience([1.0] * 12 + [3.0] * 8, [0] * 20, [1.0] * 20)
    k, by_dissimilarity, _ = cut(e, criteria=Criteria.DISSIMILARITY)
    assert k == by_dissimilarity == 17


def test_the_lower_cut_off_wins():
    # Distances jump after 12 (cut 17); scores change only after 30 (cut later).
    distance = [1.0] * 12 + [3.0] * 28
    reward = [1.0] * 30 + [0.0] * 10
    e = sorted_experience(distance, [0] * 40, reward)
    k, by_dissimilarity, by_score = cut(e)
    assert by_dissimilarity < by_score and k == by_dissimilarity
    # And the other way round: the scores change first.
    e = sorted_experience(np.linspace(1.0, 2.0, 40), [0] * 40, [1.0] * 12 + [0.0] * 28)
    k, by_dissimilarity, by_score = cut(e)
    assert by_score < by_dissimilarity and k == by_score


def test_an_action_appearing_changes_the_score_distribution_by_its_mean_not_its_share():
    # w_c holds the mean reward per action type: one experience of a new action weighs as
    # much as ten. 15 x (action 0, 1.0), then 15 x (action 1, 1.0): the window that holds
    # both equals the total (d_n = 1); only the window of action 1 alone exceeds it.
    e = sorted_experience(np.arange(30), [0] * 15 + [1] * 15, [1.0] * 30)
    assert cut(e, criteria=Criteria.SCORE)[0] == 10 + 15


def test_without_a_change_all_experience_is_used():
    e = sorted_experience(np.ones(40), [0, 1] * 20, [1.0, 0.0] * 20)
    assert cut(e) == (40, 40, 40)


def test_the_cut_off_is_never_below_the_window_plus_one():
    # The first window always counts (k = m + i, i >= 1 once it moved): a change right
    # after the first experience still keeps m + 1 of them.
    e = sorted_experience([0.0] + [5.0] * 30, [0] * 31, [1.0] + [0.0] * 30)
    assert cut(e)[0] == 11
    assert cut(e, window=4, min_experiences=4)[0] == 5


def test_the_window_size_moves_the_cut_off():
    distance = [1.0] * 12 + [3.0] * 28
    ks = [
        cut(
            sorted_experience(distance, [0] * 40, [1.0] * 40),
            window=m,
            min_experiences=m,
            criteria=Criteria.DISSIMILARITY,
        )[0]
        for m in (4, 10, 16)
    ]
    assert ks == sorted(ks) and ks[0] < ks[-1]
    assert all(k >= 12 for k in ks)


def test_selection_is_disabled_below_ten_experiences():
    changing = ([0.0] * 5 + [9.0] * 4, [0] * 9, [1.0] * 5 + [0.0] * 4)
    assert cut(sorted_experience(*changing)) == (9, 9, 9)
    ten = sorted_experience([0.0] * 5 + [9.0] * 5, [0] * 10, [1.0] * 5 + [0.0] * 5)
    assert cut(ten)[0] == 10  # no window can move yet
    # With min_experiences above the window, selection waits for it.
    e = sorted_experience([1.0] * 12 + [3.0] * 8, [0] * 20, [1.0] * 20)
    assert cut(e, min_experiences=25)[0] == 20
    assert cut(e, min_experiences=20)[0] == 17


def test_a_first_window_equal_to_the_whole_set_cuts_at_any_change():
    # d_it = 0: d_n = d_ic / 0 is infinite for any change and 0 / 0 (no change) never cuts.
    reward = [1.0] * 10 + [1.0] * 10
    e = sorted_experience(np.arange(20), [0] * 20, reward)
    assert cut(e, criteria=Criteria.SCORE)[0] == 20
    # The window's 0.0 and 2.0 average out over the whole set (d_it = 0), so the first
    # move that sees the 0.0 already cuts: k = m + 1.
    reward = [1.0] * 10 + [0.0, 2.0] + [1.0] * 10
    e = sorted_experience(np.arange(22), [0] * 22, reward)
    assert cut(e, criteria=Criteria.SCORE)[0] == 11


# -- the vectorised walk is appendix A ------------------------------------------------------
@pytest.mark.parametrize("seed", range(40))
def test_the_vectorised_cut_offs_equal_appendix_a_written_out(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(11, 120))
    m = int(rng.choice([3, 10, 16]))
    jump = int(rng.integers(1, n))
    distance = np.sort(np.concatenate([rng.uniform(0, 1, jump), rng.uniform(1, 4, n - jump)]))
    action = rng.integers(0, 4, n)
    reward = np.where(rng.random(n) < 0.5, 1.0 / rng.uniform(5, 20, n), 0.0)
    e = sorted_experience(distance, action, reward)
    k, by_dissimilarity, by_score = cut(e, window=m, min_experiences=m)
    scores = [{int(a): float(r)} for a, r in zip(action, reward, strict=True)]
    dissimilarities = [{0: float(d)} for d in distance]
    assert by_score == appendix_a(scores, scores, m)
    assert by_dissimilarity == appendix_a(dissimilarities, dissimilarities, m)
    assert k == min(by_score, by_dissimilarity)


def test_many_runs_are_cut_independently():
    a = sorted_experience([1.0] * 12 + [3.0] * 8, [0] * 20, [1.0] * 20)
    b = sorted_experience(np.ones(20), [0] * 20, [1.0] * 20)
    both = SortedExperience(
        *(np.concatenate([x, y]) for x, y in zip(vars(a).values(), vars(b).values(), strict=True))
    )
    assert ExperienceSelector().cutoffs(both).k.tolist() == [17, 20]


def test_a_prefix_with_the_whole_sets_totals_gives_the_same_cut_off_or_asks_for_more():
    rng = np.random.default_rng(3)
    distance = np.sort(np.concatenate([rng.uniform(0, 1, 30), rng.uniform(2, 3, 170)]))
    action, reward = rng.integers(0, 4, 200), rng.random(200)
    full = sorted_experience(distance, action, reward)
    expected = ExperienceSelector().cutoffs(full)
    for length in (12, 40, 80):
        prefix = SortedExperience(
            full.distance[:, :length],
            full.action[:, :length],
            full.reward[:, :length],
            full.n_total,
            full.distance_total,
            full.count_total,
            full.reward_total,
        )
        result = ExperienceSelector().cutoffs(prefix)
        if result.resolved[0]:
            assert result.k[0] == expected.k[0]
        else:
            assert expected.k[0] > length - 10


# -- fixed k and k = N -----------------------------------------------------------------------
def test_fixed_k_uses_the_k_most_similar_or_all_when_fewer():
    e = sorted_experience(np.arange(60), [0] * 60, [1.0] * 60)
    for k in (10, 50):
        assert cut(e, mode=SelectionMode.FIXED, k=k)[0] == k
    assert (
        cut(sorted_experience(np.arange(7), [0] * 7, [1.0] * 7), mode=SelectionMode.FIXED, k=50)[0]
        == 7
    )
    assert cut(e, mode=SelectionMode.ALL)[0] == 60


def test_the_statistics_cover_the_selection_and_absent_actions_are_untried():
    e = sorted_experience(np.arange(6), [0, 1, 0, 2, 1, 3], [0.1, 0.0, 0.3, 0.2, 0.5, 0.9])
    arms = selected_arms(e, np.array([4]))
    assert arms.count[0].tolist() == [2, 1, 1, 0]
    assert np.allclose(arms.mean[0], [0.2, 0.0, 0.2, 0.0])
    assert np.allclose(arms.total_sq[0], [0.1, 0.0, 0.04, 0.0])


def test_bad_hyperparameters_are_refused():
    with pytest.raises(ValueError):
        ExperienceSelector(window=0)
    with pytest.raises(ValueError):
        ExperienceSelector(mode="nearest")
