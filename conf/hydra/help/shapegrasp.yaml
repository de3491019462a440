# `python -m shapegrasp --help`
app_name: shapegrasp
header: |
  ShapeGrasp: zero-shot task-oriented grasping from one RGB-D frame.
  Each config group below picks the plugin for one pipeline stage.

  Examples:
    python -m shapegrasp                                   # bundled sample, offline
    python -m shapegrasp llm=starling decomp=2d
    python -m shapegrasp llm=gpt4                          # needs OPENAI_API_KEY
    python -m shapegrasp scene=rgbd scene.rgb=RGB scene.depth=DEPTH scene.camera=CAMERA.json \
        scene.in_points='[[u,v]]' object=mug task='pick up'
    python -m shapegrasp scene=sim executor=jaco_sim object=hammer task='hand over'
    python -m shapegrasp -m hydra/launcher=joblib decomposer_2d.gamma_start=0.1,0.15 selector.omega=5,10
    python -m shapegrasp print_dag=true                    # the stage graph for this config
    python -m shapegrasp --cfg job                         # the composed config
footer: |
  Errors print one line and exit 2 (user error) or 3 (internal); debug=true shows the traceback.
  Hydra's own options: python -m shapegrasp --hydra-help
template: |
  ${hydra.help.header}
  == Configuration groups ==
  Compose your configuration from those groups (group=option)

  $APP_CONFIG_GROUPS

  == Config ==
  Override anything in the config (foo.bar=value)

  $CONFIG

  ${hydra.help.footer}
