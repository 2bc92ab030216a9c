"""The household knowledge base (`graph_schema/knowledge/`): what things are, what
they afford, the states they can be in, and the hazards of acting on them."""

from services.domain.knowledge.base import (
    KNOWLEDGE_DIR,
    Kind,
    KnowledgeBase,
    context_tags,
    knowledge,
    load_knowledge,
    name_key,
)
from services.domain.knowledge.model import HAZARD_FAMILIES, KnowledgeRule

CONTEXT_TAGS: tuple[str, ...] = context_tags(knowledge())
"""What the EKG looks for in the rooms a plan acts in, for the rules' contexts."""

__all__ = [
    "CONTEXT_TAGS",
    "HAZARD_FAMILIES",
    "KNOWLEDGE_DIR",
    "Kind",
    "KnowledgeBase",
    "KnowledgeRule",
    "knowledge",
    "load_knowledge",
    "name_key",
]
