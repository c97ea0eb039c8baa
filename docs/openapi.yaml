openapi: 3.0.3
info:
  title: graspkit selection service
  version: 0.1.0
  description: >
    `graspkit serve --db DB --config select.yaml --listen HOST:PORT`. Ranks an object's stored
    grasps for the configured robot arm and a scene (see docs/selection.md). SI units;
    poses in the robot's base frame B, quaternions {x, y, z, w}. Errors are
    `{"error": message}` with a 4xx (bad request) or 5xx status, for every status.
    What a request may name is the operator's choice (docs/security.md): grippers are
    built-ins or those given with `--gripper-urdf`; scene mesh paths are relative to
    `--mesh-dir` (no mesh files without it). Limits (defaults; `graspkit serve --help`
    changes them): body 1 MiB, `top` at most 100 (`--max-top`), 64 scene objects
    (`--max-scene-objects`), scene mesh files 16 MiB each (`--max-mesh-size`) and 64 MiB per request (`--max-scene-mesh-size`), 10 s per request
    (`--time-budget`, 503 past it). With `--token-file`, every path but /health needs
    `Authorization: Bearer <token>` (401 without). Every answer carries `x-request-id`
    (the client's, when it sends a short one; else the server's).
security:
  - {}
  - bearer: []
paths:
  /health:
    get:
      summary: Liveness (never needs the token).
      security: []
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                additionalProperties: false
                properties: {status: {type: string, enum: [ok]}}
  /objects:
    get:
      summary: Objects in the database and their grasp counts per gripper.
      responses:
        "200":
          description: One entry per object.
          content:
            application/json:
              schema:
                type: array
                items:
                  type: object
                  required: [name, mesh, mesh_sha256, mass, grippers]
                  additionalProperties: false
                  properties:
                    name: {type: string}
                    mesh: {type: string, description: The mesh file as the grasp file named it.}
                    mesh_sha256: {type: string, nullable: true, description: SHA-256 of the mesh file, hex.}
                    mass: {type: number, nullable: true, description: "kg, at 1000 kg/m³ unless stated."}
                    grippers:
                      type: array
                      items:
                        type: object
                        required: [gripper, grasps, accepted, rejected, lift_tested, lift_held]
                        additionalProperties: false
                        properties:
                          gripper: {type: string}
                          grasps: {type: integer}
                          accepted: {type: integer}
                          rejected: {type: integer}
                          lift_tested: {type: integer, description: Grasps with a stored lift-test verdict.}
                          lift_held: {type: integer, description: Of those the ones held.}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "500": {description: "The database failed.", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "503": {$ref: "#/components/responses/OverBudget"}
  /select:
    post:
      summary: Rank the object's grasps and report the best feasible ones.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [object, object_pose]
              additionalProperties: false
              properties:
                object: {type: string, description: Object name in the database.}
                object_pose: {$ref: "#/components/schemas/Pose"}
                reference_pose: {$ref: "#/components/schemas/Pose"}
                gripper: {type: string, description: "A built-in gripper or one the operator configured (never a path). Default: the gripper with most grasps of the object."}
                top: {type: integer, minimum: 1, maximum: 100, default: 5, description: "Feasible grasps to find (mode best); the maximum is the service's --max-top."}
                target: {type: string, description: "The name of the scene object that is the object itself: the collision filter lets the closed hand touch it; a motion_plan_filter treats it as an obstacle on the way in and carries it on the lift. Default: the scene does not hold the object."}
                scene:
                  type: object
                  properties:
                    objects:
                      type: array
                      maxItems: 64
                      description: "Obstacles in B; at most the service's --max-scene-objects. Sizes, radii, heights and scales are positive and at most 1000; positions within 1000 m."
                      items:
                        type: object
                        required: [type, pose]
                        properties:
                          name: {type: string}
                          type: {type: string, enum: [box, cylinder, mesh]}
                          pose: {$ref: "#/components/schemas/Pose"}
                          size: {$ref: "#/components/schemas/Xyz"}
                          radius: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1000}
                          height: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1000}
                          path: {type: string, description: "A mesh file relative to the service's --mesh-dir, without '..'; a path outside it, missing or not a regular file gets the same 400."}
                          scale: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1000}
      responses:
        "200":
          description: The ranking.
          content:
            application/json:
              schema:
                type: object
                required: [object, gripper, best, candidates, micros, reference_pose, ranked]
                additionalProperties: false
                properties:
                  object: {type: string}
                  gripper: {type: string}
                  best: {type: integer, nullable: true}
                  candidates: {type: integer}
                  micros: {type: number, description: Time spent selecting, microseconds.}
                  notes: {type: array, items: {type: string}, description: "What the request may have meant (a scene object holding the object's origin that was not named as the target). Absent when empty."}
                  reference_pose: {$ref: "#/components/schemas/Pose"}
                  ranked:
                    type: array
                    items:
                      type: object
                      required: [grasp_id, cost, contributions, grasp_pose, status, detail]
                      additionalProperties: false
                      properties:
                        grasp_id: {type: integer}
                        cost: {type: number}
                        contributions: {type: object, additionalProperties: {type: number}}
                        grasp_pose: {$ref: "#/components/schemas/Pose"}
                        status: {type: string, enum: [feasible, rejected, not_evaluated]}
                        detail:
                          type: object
                          description: "feasible: arm_joints (radians, the arm's joint order) and, with a motion_plan_filter, motion; rejected: filter and reason (a motion_plan_filter's reason starts with its stage: grasp, approach, lift or transit); not_evaluated: empty."
                          additionalProperties: false
                          properties:
                            arm_joints: {type: array, items: {type: number}}
                            motion:
                              type: object
                              description: "The arm's motion: joint waypoints per stage (radians, joint_names order, the arm at rest at each) and the whole path timed within the joints' velocity limits and 5 rad/s²."
                              required: [joint_names, duration, transit, approach, lift, trajectory, collision_checks]
                              additionalProperties: false
                              properties:
                                joint_names: {type: array, items: {type: string}}
                                duration: {type: number, description: Seconds.}
                                transit: {type: array, items: {type: array, items: {type: number}}, description: "Current joints to the pre-grasp (RRT-Connect, shortcut)."}
                                approach: {type: array, items: {type: array, items: {type: number}}, description: "Pre-grasp to grasp, the hand on a straight line."}
                                lift: {type: array, items: {type: array, items: {type: number}}, description: "Grasp to lifted, carrying the object."}
                                trajectory:
                                  type: array
                                  items:
                                    type: object
                                    required: [t, q]
                                    additionalProperties: false
                                    properties:
                                      t: {type: number, description: Seconds from the start.}
                                      q: {type: array, items: {type: number}}
                                collision_checks: {type: integer}
                            filter: {type: string}
                            reason: {type: string}
        "400": {description: "Malformed JSON or invalid values (a non-unit quaternion, a bad scene, a mesh or gripper the service does not offer, a limit exceeded).", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "404": {description: "No such object in the database.", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "405": {description: "A method other than POST (every path answers a wrong method with 405 and a JSON error; an unknown path with 404).", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "413": {description: Body larger than 1 MiB.,  content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "415": {description: Not application/json., content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "422": {description: JSON that does not match the schema (unknown or missing fields)., content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "503": {$ref: "#/components/responses/OverBudget"}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer, description: "Only when the service was started with --token-file."}
  responses:
    Unauthorized:
      description: "The service has a token and the request did not carry it (Authorization: Bearer <token>)."
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    OverBudget:
      description: The request took longer than the service's --time-budget.
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
  schemas:
    Error:
      type: object
      required: [error]
      additionalProperties: false
      properties: {error: {type: string, description: "What is wrong, naming the field."}}
    Xyz:
      type: object
      description: "Metres. Positions lie within 1000 m of the origin; a box's size is positive in each axis."
      required: [x, "y", z]
      additionalProperties: false
      properties:
        x: {type: number, minimum: -1000, maximum: 1000}
        "y": {type: number, minimum: -1000, maximum: 1000}
        z: {type: number, minimum: -1000, maximum: 1000}
    Pose:
      type: object
      required: [position, orientation]
      additionalProperties: false
      properties:
        position: {$ref: "#/components/schemas/Xyz"}
        orientation:
          type: object
          required: [x, "y", z, w]
          additionalProperties: false
          description: A unit quaternion (norm 1 within 1e-3; normalised on read).
          properties:
            x: {type: number, minimum: -1, maximum: 1}
            "y": {type: number, minimum: -1, maximum: 1}
            z: {type: number, minimum: -1, maximum: 1}
            w: {type: number, minimum: -1, maximum: 1}
