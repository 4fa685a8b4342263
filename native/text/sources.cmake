# Sources of the text layer (caption tokenizer and vocabulary, WordNet front end, text encoders).
set(HITMM_TEXT_SOURCES
  text/caption_tokenizer.cpp
  text/vocabulary.cpp
  text/wordnet.cpp
  text/stop_words.cpp
  text/lexical_front_end.cpp
  text/token_batch.cpp
  text/text_config.cpp
  text/text_transformer.cpp
  text/text_encoder.cpp
  text/builtin_text_encoder.cpp
  text/torchscript_text_encoder.cpp
)
