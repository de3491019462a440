# Segment Anything prompted with the in-points (the paper's choice). Needs segment_anything + torch
# (or mobile_sam for vit_t) and a checkpoint file you supply.
plugin: sam
checkpoint: ${oc.env:SHAPEGRASP_SAM_CHECKPOINT,null}  # path to the .pth/.pt checkpoint
model_type: vit_b            # vit_h | vit_l | vit_b | vit_t (MobileSAM), matching the checkpoint
device: auto                 # auto (cuda if available) | cpu | cuda | cuda:N
multimask: true              # ask for 3 masks, keep the best-scoring
seed_radius_px: 6            # an in-point this close to a blob selects it
max_hole_px: 40              # enclosed holes up to this area are filled
min_area_px: 50              # a smaller mask is an error
