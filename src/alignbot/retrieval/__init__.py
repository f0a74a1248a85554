"""Case-based retrieval (paper section IV-B): past approved plans for similar tasks."""

from alignbot.retrieval.config import RetrievalConfig, TfidfSettings
from alignbot.retrieval.index import CaseIndex, StatsUpdate
from alignbot.retrieval.retriever import CaseRetriever

__all__ = ["CaseIndex", "CaseRetriever", "RetrievalConfig", "StatsUpdate", "TfidfSettings"]
