"""``--base-model tiny``: a small LLaVA-architecture model built here, with no download.

A CLIP-style vision tower (2 layers of 64), a two-layer projector and a Llama-style language
model (2 layers of 128), with 16 image tokens (a 64x64 picture in 16x16 patches). Its weights are
random and its tokenizer is trained on the dataset text, so everything runs on a CPU in seconds;
it is for tests, demos and the CPU benchmark, not for quality.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from alignbot.training.conversation import IMAGE_TOKEN, chat_template
from alignbot.training.tokenizer import train_tokenizer

if TYPE_CHECKING:
    from transformers import LlavaForConditionalGeneration, LlavaProcessor

TINY = "tiny"
TINY_LR = 2e-3  # a random model learns nothing in 60 epochs at the paper's 2e-5


@dataclass(frozen=True)
class TinyShape:
    image_size: int = 64
    patch_size: int = 16
    vision_hidden: int = 64
    vision_layers: int = 2
    vision_heads: int = 2
    text_hidden: int = 128
    text_layers: int = 2
    text_heads: int = 4
    text_intermediate: int = 256
    max_positions: int = 1024
    vocab_size: int = 4000  # upper bound: BPE stops merging when the corpus runs out

    @property
    def image_tokens(self) -> int:
        return (self.image_size // self.patch_size) ** 2


def tiny_processor(texts: Iterable[str], shape: TinyShape = TinyShape()) -> LlavaProcessor:
    from transformers import CLIPImageProcessorPil, LlavaProcessor

    tokenizer = train_tokenizer(texts, shape.vocab_size)
    side = {"height": shape.image_size, "width": shape.image_size}
    images = CLIPImageProcessorPil(size={"shortest_edge": shape.image_size}, crop_size=side)
    return LlavaProcessor(
        image_processor=images,
        tokenizer=tokenizer,
        patch_size=shape.patch_size,
        vision_feature_select_strategy="default",
        num_additional_image_tokens=1,  # CLIP's CLS position, dropped by "default"
        chat_template=chat_template(),
    )


def tiny_model(
    processor: LlavaProcessor, shape: TinyShape = TinyShape(), seed: int = 0
) -> LlavaForConditionalGeneration:
    import torch
    from transformers import CLIPVisionConfig, LlamaConfig, LlavaConfig
    from transformers import LlavaForConditionalGeneration as Llava

    tokenizer = processor.tokenizer
    vision = CLIPVisionConfig(
        hidden_size=shape.vision_hidden,
        intermediate_size=2 * shape.vision_hidden,
        num_hidden_layers=shape.vision_layers,
        num_attention_heads=shape.vision_heads,
        image_size=shape.image_size,
        patch_size=shape.patch_size,
    )
    text = LlamaConfig(
        vocab_size=len(tokenizer),
        hidden_size=shape.text_hidden,
        intermediate_size=shape.text_intermediate,
        num_hidden_layers=shape.text_layers,
        num_attention_heads=shape.text_heads,
        num_key_value_heads=shape.text_heads,
        max_position_embeddings=shape.max_positions,
        pad_token_id=tokenizer.pad_token_id,
        bos_token_id=tokenizer.bos_token_id,
        eos_token_id=tokenizer.eos_token_id,
    )
    config = LlavaConfig(
        vision_config=vision,
        text_config=text,
        image_token_index=tokenizer.convert_tokens_to_ids(IMAGE_TOKEN),
        image_seq_length=shape.image_tokens,
        vision_feature_layer=-2,
        vision_feature_select_strategy="default",
    )
    torch.manual_seed(seed)
    model = Llava(config)
    model.generation_config.pad_token_id = tokenizer.pad_token_id
    model.generation_config.eos_token_id = tokenizer.eos_token_id
    return model
