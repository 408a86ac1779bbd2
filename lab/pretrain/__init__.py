"""Pretraining the DINOv2- and SigLIP-shaped vision towers on lab renders (``navlab pretrain CONFIG``).

No pretrained weights can be downloaded here, so the lab makes its own from what it can render and the labels
the simulator knows. Three stages, each resumable:

1. **Corpus** (``lab.pretrain.corpus``): views rendered from every scene kind (``apartment``: 4-room flats,
   ``studio``: one-room studios, ``district``: the city, ``road``: the highway-env mirror) at every body's camera
   heights, pitches and FoVs, with lighting and structure-colour randomisation. Shards
   ``OUT/corpus/{split}-{NNNNN}.npz`` (``split`` is ``train`` or ``eval``; eval shards use held-out scene seeds),
   written atomically (temporary name + rename), so a killed run keeps every finished shard. Arrays per shard
   (``N`` views, ``S`` = image size):

   - ``rgb`` uint8 ``(N, S, S, 3)``; ``depth`` float16 ``(N, S, S)`` [m] (clipped at the camera's far plane);
   - ``category`` uint8 ``(N, S, S)``: 0 for structure (floor, walls, road, sky), else 1 + index into
     ``CATEGORIES``; ``colour`` uint8 ``(N, S, S)``: 0 for none, else 1 + index into ``COLOURS``;
   - ``instance`` uint8 ``(N, S, S)``: 0 for structure, else 1 + the index of the object in that view's list
     (up to 254 objects a view);
   - ``caption`` str ``(N,)``: what is in view, from scene metadata (``lab.pretrain.captions``);
   - ``kind`` str ``(N,)``, ``scene_seed`` int64 ``(N,)``, ``height`` / ``pitch`` / ``hfov`` float32 ``(N,)``
     [m, rad, rad].

   ``OUT/corpus/corpus.json`` lists ``categories``, ``colours``, the image size and the shard counts.
2. **Training** (``lab.pretrain.train``): the SigLIP-shaped tower with SigLIP's sigmoid image-text loss
   against a small transformers ``SiglipTextModel`` on the captions; the DINOv2-shaped tower with the objectives
   chosen by measurement (docs/navfom.md).
3. **Towers**: ``save_pretrained`` directories ``OUT/towers/dinov2``, ``OUT/towers/siglip`` (and the text tower
   ``OUT/towers/siglip_text`` with its word vocabulary, used by the retrieval probe), loaded by NavFoM through
   ``dinov2_path`` / ``siglip_path`` exactly as real weights are.

Per-view labels for probes and dense heads derive from the maps (``lab.pretrain.labels``).
"""
