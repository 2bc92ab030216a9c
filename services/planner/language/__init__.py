"""Understanding what people say: the vocabulary (data) and the grammar (code)."""

from services.planner.language.analysis import Analyser, analyse
from services.planner.language.lexicon import Lexicon, lexicon

__all__ = ["Analyser", "Lexicon", "analyse", "lexicon"]
