"""The grammar is the ontology's and the symbolic recoverer's: every sentence it draws
parses, and a synonym added to a copy of the ontology file is in it."""

import numpy as np
import pytest

from rs_speech.commands import Command, normalise, read_commands
from rs_speech.config import ONTOLOGY_FILE, load_speech
from rs_speech.recognition import Recognition
from rs_speech.understanding import Meaning, understand
from rs_util.sentence import parse_sentence

SPEECH = load_speech()


def test_every_drawn_sentence_is_a_command_or_parses_as_a_scene():
    rng = np.random.default_rng(3)
    kinds = set()
    for _ in range(300):
        sentence = SPEECH.grammar.sample(rng)
        if sentence in SPEECH.commands:
            kinds.add("command")
            continue
        concepts = parse_sentence(sentence, SPEECH.ontology)
        assert len(concepts) <= SPEECH.grammar.max_phrases
        kinds.add("scene" if concepts else "nothing")
    assert kinds == {"command", "scene", "nothing"}


def test_the_jsgf_names_the_words_phrases_and_commands():
    text = SPEECH.grammar.jsgf(factored=False)
    assert text.startswith("#JSGF V1.0;")
    for said in ("a distant red person", "a yellow box", "on the left", "in the middle"):
        assert said in text
    for command in ("push it", "ask the person", "take another route", "go on", "stop"):
        assert command in text
    assert "an red" not in text and "a distant" in text
    factored = SPEECH.grammar.jsgf()
    assert "a ( distant | nearby | <NULL> ) ( blue | green | red | yellow | <NULL> )" in factored


def fsg(grammar, tmp_path, factored=True):
    """The grammar's JSGF as pocketsphinx compiles it."""
    from pocketsphinx import FsgModel, LogMath

    path = tmp_path / f"{'factored' if factored else 'listed'}.jsgf"
    path.write_text(grammar.jsgf(factored=factored))
    return FsgModel.jsgf_read_file(str(path), LogMath(), 1.0)


def transitions(model, path):
    """The compiled grammar's word and null transitions (its nulls closed) as pocketsphinx
    writes them, its start and final states."""
    model.writefile(str(path))
    arcs: dict[str | None, list[tuple[int, int, float]]] = {}
    states = {}
    for line in path.read_text().splitlines():
        field = line.split()
        if field[:1] in (["START_STATE"], ["FINAL_STATE"]):
            states[field[0]] = int(field[1])
        elif field[:1] == ["TRANSITION"]:
            word = field[4] if len(field) > 4 else None
            arcs.setdefault(word, []).append((int(field[1]), int(field[2]), float(field[3])))
    return arcs, states["START_STATE"], states["FINAL_STATE"]


def best_path_probability(grammar, sentence):
    """The probability of the sentence's likeliest path through ``transitions``; 0 if none."""
    arcs, start, final = grammar

    def step(best, word):
        after = dict(best) if word is None else {}
        for source, target, p in arcs.get(word, []):
            if source in best:
                after[target] = max(after.get(target, 0.0), best[source] * p)
        return after

    best = step({start: 1.0}, None)
    for word in sentence.split():
        best = step(step(best, word), None)
    return best.get(final, 0.0)


def variants(sentence):
    """The sentence, with two neighbouring words swapped and with the other article."""
    words = sentence.split()
    yield sentence
    for i in range(len(words) - 1):
        yield " ".join([*words[:i], words[i + 1], words[i], *words[i + 2 :]])
    for i, word in enumerate(words):
        if word in ("a", "an"):
            yield " ".join([*words[:i], "an" if word == "a" else "a", *words[i + 1 :]])


@pytest.mark.parametrize(
    ("synonyms", "also"),
    [("{}", []), ("{ball: [orb], box: [crate]}", ["there is an orb", "there is a red orb"])],
)
def test_the_factored_grammar_says_what_the_listed_one_says(tmp_path, synonyms, also):
    # with "orb" some heads take "an": the factored heads branch on the article
    text = ONTOLOGY_FILE.read_text().replace("  synonyms: {}\n", f"  synonyms: {synonyms}\n")
    (tmp_path / "ontology.yaml").write_text(text)
    settings = tmp_path / "speech.yaml"
    settings.write_text(
        f"grammar: {{ontology: {tmp_path / 'ontology.yaml'}}}\n"
        "commands: {push it: push, push the box: push, go: continue, go on: continue}\n"
    )
    grammar = load_speech(settings).grammar
    factored, listed = fsg(grammar, tmp_path), fsg(grammar, tmp_path, factored=False)
    rng = np.random.default_rng(7)
    said = {grammar.sample(rng) for _ in range(400)} | set(also) | {"go", "go on"}
    heard = {variant for sentence in said for variant in variants(sentence)}
    accepted = {s for s in heard if listed.accept(s)}
    assert said <= accepted and len(accepted) < len(heard)
    assert {s for s in heard if factored.accept(s)} == accepted
    listed, factored = (
        transitions(listed, tmp_path / "l.fsg"),
        transitions(factored, tmp_path / "f.fsg"),
    )
    for sentence in said:  # and each with the same probability
        probability = best_path_probability(listed, sentence)
        assert probability > 0.0
        assert best_path_probability(factored, sentence) == pytest.approx(probability, rel=1e-3)


def test_the_thesis_sentence_is_a_sentence_of_the_grammar():
    said = normalise("There is a red ball nearby on the left and a distant person in the middle.")
    heard = understand(Recognition(said, 0.9, 3.0), SPEECH.ontology, SPEECH.commands, 0.05)
    assert heard.meaning is Meaning.SCENE
    assert [c.label for c in heard.concepts] == ["nearby-left-red-ball", "distant-middle-person"]


def test_a_synonym_added_to_a_copy_of_the_ontology_file_is_in_the_grammar(tmp_path):
    text = ONTOLOGY_FILE.read_text()
    ontology = tmp_path / "ontology.yaml"
    ontology.write_text(text.replace("  synonyms: {}\n", "  synonyms: {person: [human]}\n"))
    settings = tmp_path / "speech.yaml"
    settings.write_text(f"grammar: {{ontology: {ontology}}}\ncommands: {{push it: push}}\n")
    speech = load_speech(settings)
    assert "human" in speech.grammar.words() and "a red human" in speech.grammar.jsgf(
        factored=False
    )
    assert fsg(speech.grammar, tmp_path).accept("there is a red human")
    heard = understand(
        Recognition("there is a human nearby", 0.5, 1.0), speech.ontology, speech.commands, 0.05
    )
    assert [c.label for c in heard.concepts] == ["nearby-person"]


def test_commands_name_the_recoveries_and_unknown_ones_are_refused():
    assert SPEECH.commands["push it"] is Command.PUSH
    assert SPEECH.commands["take another route"].solution.value == "alternative_route"
    assert SPEECH.commands["stop"].solution is None
    with pytest.raises(ValueError, match="unknown command 'dance'"):
        read_commands({"dance now": "dance"})


@pytest.mark.parametrize(
    ("text", "confidence", "meaning", "reason"),
    [
        ("push it", 0.5, Meaning.COMMAND, ""),
        ("", 0.0, Meaning.NOT_UNDERSTOOD, "nothing was heard"),
        ("push it", 0.01, Meaning.NOT_UNDERSTOOD, "confidence 0.010 under 0.050"),
        ("there is a ball in the", 0.5, Meaning.NOT_UNDERSTOOD, "a broken phrase 'in the'"),
    ],
)
def test_what_a_heard_sentence_means(text, confidence, meaning, reason):
    heard = understand(Recognition(text, confidence, 1.0), SPEECH.ontology, SPEECH.commands, 0.05)
    assert heard.meaning is meaning
    assert heard.reason.startswith(reason)
