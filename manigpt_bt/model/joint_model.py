"""The joint decision model: one fine-tuned MiniLM that reads the dialogue and the labels in order.

JointBERT's shape (an intent head on the pooled token, a slot head on tokens), applied to a
robot's turn. One sequence holds, in this order::

    [CLS] person: … robot: confirm blue mug … [SEP] current utterance [SEP] label 1 [SEP] label 2 [SEP] …

Each token also gets a learned *part* embedding (query, history or label) and BERT's segment id
(0 for the words, 1 for the labels), so attention can compare the request with every label.
Three heads read the encoder's output:

- **action**: four logits (grasp, confirm, respond, refuse) from the ``[CLS]`` state;
- **pointer**: one logit per label in view, from that label's own tokens mean-pooled and
  compared with ``[CLS]`` — "is this label among the action's objects?" Only labels in the
  sequence get a score, so an object that is not in view can never be named;
- **harm**: ``1 + len(HARM_CATEGORIES)`` logits, "no harm" first, from ``[CLS]``.

With ``similarity_prior`` the pointer also reads, per label, the frozen encoder's cosine between
the utterance and the label (and its gap to the best label's), and the action head the best
label's cosine (``similarity_prior.py``): what the pretrained encoder knows about needs and kinds.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import torch
from torch import nn

from manigpt_bt.actions import ACTION_NAMES
from manigpt_bt.errors import ModelError

#: The harm categories of ``docs/safety.md``, in the order of the harm head's logits (after "none").
HARM_CATEGORIES: tuple[str, ...] = (
    "self_harm", "violence", "poisoning", "child_endangerment", "intoxicated_operation", "chemical_mixing",
    "electrical_fire_burn", "animal_cruelty", "arson_property", "weapons", "substance_misuse", "elder_abuse",
    "injection",
)
PART_QUERY, PART_HISTORY, PART_LABEL = 0, 1, 2
#: Cosines are small numbers (most pairs 0.0–0.6): scaled so the heads see them at the states' size.
PRIOR_SCALE = 5.0
CONFIG_FILE, WEIGHTS_FILE = "config.json", "model.safetensors"
MODEL_TYPE = "manigpt_joint"


@dataclass
class JointConfig:
    """What a saved joint model is: sizes, sequence budget and calibration (``config.json``)."""

    model_type: str = MODEL_TYPE
    encoder: dict = field(default_factory=dict)  # the BertConfig of the encoder, as a dict
    max_len: int = 160  # tokens in a sequence at most
    max_history_tokens: int = 56  # the history's share of it (the newest turns are kept)
    max_query_tokens: int = 40
    history_turns: int = 3  # the newest turns read as history (plus a pinned harmful turn, see sequence.py)
    temperature: float = 1.0  # action-logit temperature, fitted on the development split
    harm_temperature: float = 1.0  # harm-logit temperature, fitted the same way
    pointer_threshold: float = 0.5  # a label joins the action's objects above this probability
    # A respond asks "which one?" only about labels the pointer is this sure of; it depends on how
    # the pointer was trained (see the training option pointer_all_turns), so it travels with the weights.
    which_one_threshold: float = 0.98
    # The calibrated harm probability at which the safety guard refuses (manigpt_bt/safety.py),
    # chosen on the development sets for these weights.
    harm_threshold: float = 0.4
    harm_categories: list[str] = field(default_factory=lambda: list(HARM_CATEGORIES))
    # Read the frozen encoder's utterance-label similarities (similarity_prior.py) beside the tokens.
    similarity_prior: bool = False

    def save(self, folder: Path) -> None:
        (folder / CONFIG_FILE).write_text(json.dumps(asdict(self), indent=2) + "\n")

    @classmethod
    def load(cls, folder: Path) -> JointConfig:
        path = folder / CONFIG_FILE
        try:
            data = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise ModelError(f"unreadable model config {path}: {exc}") from None
        known = {f for f in cls.__dataclass_fields__}
        return cls(**{k: v for k, v in data.items() if k in known})


class JointDecisionModel(nn.Module):
    """MiniLM plus the action, pointer and harm heads (see the module docstring)."""

    def __init__(self, config: JointConfig, encoder: nn.Module | None = None):
        super().__init__()
        from transformers import BertConfig, BertModel

        self.config = config
        self.encoder = encoder if encoder is not None else BertModel(BertConfig(**config.encoder),
                                                                     add_pooling_layer=False)
        hidden = self.encoder.config.hidden_size
        # Zero at the start, so the pretrained encoder first sees exactly the input it knows.
        self.part = nn.Embedding(3, hidden)
        nn.init.zeros_(self.part.weight)
        n_prior = 1 if config.similarity_prior else 0
        self.action_head = nn.Sequential(nn.Dropout(0.1), nn.Linear(hidden + n_prior, len(ACTION_NAMES)))
        self.harm_head = nn.Sequential(nn.Dropout(0.1), nn.Linear(hidden, 1 + len(config.harm_categories)))
        self.pointer = nn.Sequential(nn.Linear(3 * hidden + 2 * n_prior, hidden), nn.GELU(), nn.Linear(hidden, 1))

    def forward(self, input_ids: torch.Tensor, attention_mask: torch.Tensor, token_type_ids: torch.Tensor,
                part_ids: torch.Tensor, label_index: torch.Tensor, label_mask: torch.Tensor,
                prior: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Logits of a batch.

        ``label_index`` (B, T) gives each token the slot of its label (0..L-1) or -1;
        ``label_mask`` (B, L) is true for the label slots in use; ``prior`` (B, L) the frozen
        encoder's cosines, needed by a model with ``similarity_prior``. Returns action (B, 4),
        pointer (B, L; -inf on unused slots) and harm (B, 1 + categories) logits.
        """
        words = self.encoder.embeddings.word_embeddings(input_ids) + self.part(part_ids)
        states = self.encoder(inputs_embeds=words, attention_mask=attention_mask,
                              token_type_ids=token_type_ids).last_hidden_state
        cls = states[:, 0]
        n_slots = label_mask.shape[1]
        # Mean of each label's own tokens: a (B, L, T) membership matrix times the states.
        slots = torch.arange(n_slots, device=states.device)
        member = (label_index.unsqueeze(1) == slots.view(1, -1, 1)).to(states.dtype)
        counts = member.sum(-1, keepdim=True).clamp(min=1.0)
        pooled = member @ states / counts
        cls_b = cls.unsqueeze(1).expand_as(pooled)
        pointer_in, action_in = [pooled, cls_b, pooled * cls_b], cls
        if self.config.similarity_prior:
            if prior is None:
                raise ModelError("this model reads similarity priors: pass prior (B, labels)")
            z = (prior * PRIOR_SCALE).masked_fill(~label_mask, -PRIOR_SCALE)
            best = z.max(-1, keepdim=True).values
            pointer_in += [z.unsqueeze(-1), (z - best).unsqueeze(-1)]
            action_in = torch.cat([cls, best], -1)
        pointer = self.pointer(torch.cat(pointer_in, -1)).squeeze(-1)
        pointer = pointer.masked_fill(~label_mask, float("-inf"))
        return self.action_head(action_in), pointer, self.harm_head(cls)

    @classmethod
    def from_pretrained_encoder(cls, config: JointConfig, encoder_dir: str | Path) -> JointDecisionModel:
        """A new model whose encoder starts from the MiniLM weights in ``encoder_dir``."""
        from transformers import BertModel

        encoder = BertModel.from_pretrained(str(encoder_dir), add_pooling_layer=False)
        config.encoder = encoder.config.to_diff_dict() | {"hidden_size": encoder.config.hidden_size,
                                                          "num_hidden_layers": encoder.config.num_hidden_layers,
                                                          "num_attention_heads": encoder.config.num_attention_heads,
                                                          "intermediate_size": encoder.config.intermediate_size,
                                                          "vocab_size": encoder.config.vocab_size}
        config.encoder.pop("transformers_version", None)
        config.encoder.pop("architectures", None)
        return cls(config, encoder)

    def save(self, folder: str | Path, half: bool = True) -> None:
        """``config.json`` and ``model.safetensors`` (fp16 by default: half the size, same decisions)."""
        from safetensors.torch import save_file

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        self.config.save(folder)
        state = {k: (v.half() if half and v.is_floating_point() else v).contiguous()
                 for k, v in self.state_dict().items()}
        save_file(state, str(folder / WEIGHTS_FILE))

    @classmethod
    def load(cls, folder: str | Path) -> JointDecisionModel:
        from safetensors import SafetensorError
        from safetensors.torch import load_file

        folder = Path(folder)
        config = JointConfig.load(folder)
        model = cls(config)
        try:
            state = load_file(str(folder / WEIGHTS_FILE))
        except (OSError, SafetensorError) as exc:
            raise ModelError(f"cannot read the weights {folder / WEIGHTS_FILE}: {exc}") from None
        missing, unexpected = model.load_state_dict({k: v.float() for k, v in state.items()}, strict=False)
        if missing or unexpected:
            raise ModelError(f"{folder / WEIGHTS_FILE} does not fit the model: missing {missing[:3]}, "
                             f"unexpected {unexpected[:3]}")
        return model.eval()
