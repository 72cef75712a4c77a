"""Configuration of the embedded Mani-GPT (frozen MiniLM encoder + trained head and reply decoder)."""

from __future__ import annotations

from transformers import PreTrainedConfig

from manigpt_bt.model.features import HISTORY_TURNS, LABEL_FEATURES, MAX_QUERY_TOKENS


class ManiGptConfig(PreTrainedConfig):
    """Sizes of the trained parts. The encoder (all-MiniLM-L6-v2) is fixed and not stored.

    ``reply_vocab`` lists the WordPiece ids the reply decoder can write from its vocabulary;
    anything else it copies (labels in view, words of the query).
    ``use_tokens``/``use_lexical``/``use_similarity`` switch input groups off for ablations;
    ``bilinear`` adds a learned metric ``q·W·l`` between the query's and each label's sentence
    embedding to the object score (how well this object serves what was said).
    ``global_features`` > 0 means the model reads the knowledge index (shipped beside the
    weights): ``label_features`` then includes its per-label columns, and the action token
    gets ``global_features`` per-turn ones.
    ``count_head`` adds a head on the action token that says how many objects the action takes
    (1 to ``MAX_OBJECTS``): the decision then hands over that many of the likeliest labels,
    instead of adding every further label whose own probability passes a fixed threshold.
    ``exclusion_feature`` makes the head read one more label column, whether the query names the
    label to rule it out ("the mug, not the fork"; ``features.excluded``), through a vector of its
    own added to the label's token. Heads trained before it existed do not read it.
    ``clause_feature`` makes it read the knowledge columns of the query's parts too (a request that
    states two needs; ``KnowledgeIndex.clause_features``), through a linear map of its own.
    ``tune_top_layer`` gives the head its own copy of the encoder's top layer over the query's
    tokens (its weights are stored with the head; the states below it come from the frozen encoder).
    """

    model_type = "manigpt_embedded"

    def __init__(self, d_model: int = 256, n_heads: int = 4, n_layers: int = 3, d_ff: int = 512,
                 dec_layers: int = 2, dropout: float = 0.1, reply_vocab: list[int] | None = None,
                 max_reply_tokens: int = 40, use_tokens: bool = True, use_lexical: bool = True,
                 use_similarity: bool = True, label_features: int = LABEL_FEATURES,
                 history_turns: int = HISTORY_TURNS, max_query_tokens: int = MAX_QUERY_TOKENS + 2,
                 fallback_threshold: float = 0.0, bilinear: bool = False, global_features: int = 0,
                 count_head: bool = False, tune_top_layer: bool = False, exclusion_feature: bool = False,
                 clause_feature: bool = False, **kwargs):
        self.d_model = d_model
        self.n_heads = n_heads
        self.n_layers = n_layers
        self.d_ff = d_ff
        self.dec_layers = dec_layers
        self.dropout = dropout
        self.reply_vocab = list(reply_vocab or [])
        self.max_reply_tokens = max_reply_tokens
        self.use_tokens = use_tokens
        self.use_lexical = use_lexical
        self.use_similarity = use_similarity
        self.label_features = label_features
        self.history_turns = history_turns
        self.max_query_tokens = max_query_tokens
        self.fallback_threshold = fallback_threshold
        self.bilinear = bilinear
        self.global_features = global_features
        self.count_head = count_head
        self.tune_top_layer = tune_top_layer
        self.exclusion_feature = exclusion_feature
        self.clause_feature = clause_feature
        super().__init__(**kwargs)
