# Sources of the tokenizer layer (RVQ-VAE).
set(HITMM_TOKENIZER_SOURCES
  tokenizer/tokenizer_config.cpp
  tokenizer/resnet1d.cpp
  tokenizer/encoder_decoder.cpp
  tokenizer/quantizer.cpp
  tokenizer/residual_vq.cpp
  tokenizer/tokenizer_losses.cpp
  tokenizer/rvq_vae.cpp
  tokenizer/tokenizer_checkpoint.cpp
  tokenizer/motion_tokenizer.cpp
)
