openapi: 3.0.3
info:
  title: graspkit selection service
  version: 0.1.0
  description: >
    `graspkit serve --db DB --config select.yaml --listen HOST:PORT`. Ranks an object's stored
    grasps for the configured robot arm and a scene (see docs/selection.md). SI units;
    poses in the robot's base frame B, quaternions {x, y, z, w}. Errors are
    `{"error": message}` with a 4xx (bad request) or 5xx status.
paths:
  /health:
    get:
      summary: Liveness.
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema: {type: object, properties: {status: {type: string, enum: [ok]}}}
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
                  properties:
                    name: {type: string}
                    mesh: {type: string}
                    grippers:
                      type: array
                      items:
                        type: object
                        properties:
                          gripper: {type: string}
                          grasps: {type: integer}
                          accepted: {type: integer}
                          rejected: {type: integer}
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
                gripper: {type: string, description: "Default: the gripper with most grasps of the object."}
                top: {type: integer, minimum: 1, default: 5, description: Feasible grasps to find (mode best).}
                scene:
                  type: object
                  properties:
                    objects:
                      type: array
                      items:
                        type: object
                        required: [type, pose]
                        properties:
                          name: {type: string}
                          type: {type: string, enum: [box, cylinder, mesh]}
                          pose: {$ref: "#/components/schemas/Pose"}
                          size: {$ref: "#/components/schemas/Xyz"}
                          radius: {type: number}
                          height: {type: number}
                          path: {type: string}
                          scale: {type: number}
      responses:
        "200":
          description: The ranking.
          content:
            application/json:
              schema:
                type: object
                properties:
                  object: {type: string}
                  gripper: {type: string}
                  best: {type: integer, nullable: true}
                  candidates: {type: integer}
                  micros: {type: number, description: Time spent selecting, microseconds.}
                  reference_pose: {$ref: "#/components/schemas/Pose"}
                  ranked:
                    type: array
                    items:
                      type: object
                      properties:
                        grasp_id: {type: integer}
                        cost: {type: number}
                        contributions: {type: object, additionalProperties: {type: number}}
                        grasp_pose: {$ref: "#/components/schemas/Pose"}
                        status: {type: string, enum: [feasible, rejected, not_evaluated]}
                        detail:
                          type: object
                          properties:
                            arm_joints: {type: array, items: {type: number}}
                            filter: {type: string}
                            reason: {type: string}
        "400": {description: Malformed JSON or invalid values (a non-unit quaternion, a bad scene).}
        "404": {description: No such object in the database.}
        "413": {description: Body larger than 1 MiB.}
        "415": {description: Not application/json.}
        "422": {description: JSON that does not match the schema (unknown or missing fields).}
components:
  schemas:
    Xyz:
      type: object
      required: [x, y, z]
      properties: {x: {type: number}, y: {type: number}, z: {type: number}}
    Pose:
      type: object
      required: [position, orientation]
      properties:
        position: {$ref: "#/components/schemas/Xyz"}
        orientation:
          type: object
          required: [x, y, z, w]
          properties: {x: {type: number}, y: {type: number}, z: {type: number}, w: {type: number}}
