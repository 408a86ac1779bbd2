"""Training NavFoM on lab data (``navlab train CONFIG``): samples from Parquet datasets, the co-training
loop (AdamW, warm-up + cosine, clipping, checkpoints, TensorBoard) and data-parallel runs under torchrun."""
