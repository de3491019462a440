# A Ray cluster through Hydra's Ray launcher (pip install hydra-ray-launcher==1.2.1; it pulls ray).
#   ray start --head   (or an existing cluster: RAY_ADDRESS=ray://host:10001)
#   python -m shapegrasp -m hydra/launcher=shapegrasp_ray decomposer_2d.gamma_start=0.1,0.15,0.2
# ray.init.address null starts a local Ray; set it to 'auto' or the cluster's address.
defaults:
  - ray
  - _self_

ray:
  init:
    address: null
  remote:
    num_cpus: 1            # one pipeline run per CPU
